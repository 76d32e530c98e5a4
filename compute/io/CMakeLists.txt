# hs_io: every file hairsketch reads or writes (scenes, heads, grooms, exports), written atomically.
hs_module(hs_io PUBLIC hs_geometry PRIVATE nlohmann_json::nlohmann_json)
