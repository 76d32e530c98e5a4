# hs_window: the sketching window (GLFW, swapchain, Dear ImGui panels, the wisp under the pen).
hs_module(hs_window PUBLIC hs_render hs_media hs_content hs_document hs_input glfw PkgConfig::IMGUI
          PRIVATE nlohmann_json::nlohmann_json)
