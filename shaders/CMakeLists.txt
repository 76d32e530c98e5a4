# hs_shaders: every kernel and render stage, compiled to SPIR-V at build time and embedded as headers.
file(GLOB HS_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.comp ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
hs_add_shaders(TARGET hs_shaders SOURCES ${HS_SHADER_SOURCES})
