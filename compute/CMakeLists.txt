# hs_compute: the hair system as host-side objects, plus reference/ (plain C++ of every kernel).
file(GLOB HS_COMPUTE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(hs_compute STATIC ${HS_COMPUTE_SOURCES})
target_include_directories(hs_compute PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hs_compute
  PUBLIC hs_engine hs_shaders glm::glm
  PRIVATE hs_warnings nlohmann_json::nlohmann_json)
