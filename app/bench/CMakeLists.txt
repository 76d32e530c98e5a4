# hs_bench: `hairsketch bench`: timed frames, the CPU reference frame, tables and plots.
hs_module(hs_bench PUBLIC hs_render hs_media hs_content hs_reference PRIVATE hs_window nlohmann_json::nlohmann_json)
