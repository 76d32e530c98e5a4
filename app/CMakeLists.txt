# hs_app: renderer glue, image output and the command-line program; hairsketch: its entry point.
# input/: tablet reports (HID descriptors, pen decoding, libusb and hidraw backends, recordings).
file(GLOB HS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/input/*.cpp)
list(FILTER HS_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(hs_app STATIC ${HS_APP_SOURCES})
target_include_directories(hs_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/input)
target_link_libraries(hs_app PUBLIC hs_compute PkgConfig::LIBUSB glfw PkgConfig::IMGUI Threads::Threads PRIVATE hs_warnings nlohmann_json::nlohmann_json CLI11::CLI11)

add_executable(hairsketch main.cpp)
target_link_libraries(hairsketch PRIVATE hs_app hs_warnings CLI11::CLI11)
