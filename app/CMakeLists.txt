# hs_app: renderer glue, image output and the command-line program; hairsketch: its entry point.
file(GLOB HS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HS_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(hs_app STATIC ${HS_APP_SOURCES})
target_include_directories(hs_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hs_app PUBLIC hs_compute PRIVATE hs_warnings nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(hairsketch main.cpp)
target_link_libraries(hairsketch PRIVATE hs_app hs_warnings CLI11::CLI11)
