# hairsketch: the command-line program; hs_cli: its subcommands.
hs_module(hs_cli PUBLIC hs_render hs_content hs_media PRIVATE nlohmann_json::nlohmann_json)
add_executable(hairsketch main.cpp)
target_link_libraries(hairsketch PRIVATE hs_cli hs_bench hs_window hs_warnings CLI11::CLI11)
set_target_properties(hairsketch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app) # build/app/hairsketch, as the README says
