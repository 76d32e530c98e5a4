# The program, one target per folder: media <- render <- {bench, window} <- cli; input and
# document beside them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_package(glfw3 3.3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_subdirectory(media)
add_subdirectory(input)
add_subdirectory(document)
add_subdirectory(render)
add_subdirectory(bench)
add_subdirectory(window)
add_subdirectory(cli)
