# hs_module(<target> [PUBLIC deps...] [PRIVATE deps...]): a static library of the .cpp files of the
# current folder (main.cpp aside), whose include directory is that folder alone. A header is seen
# only by targets that link its folder's target, so an include against the dependency order fails
# to compile.
function(hs_module name)
  cmake_parse_arguments(ARG "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE hs_warnings ${ARG_PRIVATE})
endfunction()
