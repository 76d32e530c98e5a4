# hs_engine: Vulkan only, no hair vocabulary.
file(GLOB HS_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hs_engine STATIC ${HS_ENGINE_SOURCES})
target_include_directories(hs_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hs_engine PUBLIC Vulkan::Vulkan PRIVATE hs_warnings)
