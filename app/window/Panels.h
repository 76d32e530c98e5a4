// Dear ImGui on the sketching window: its GLFW input, and its Vulkan drawing inside the
// presenter's render pass over the blitted picture.
#pragma once

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace hs::engine {
class Context;
class Presenter;
} // namespace hs::engine

namespace hs::app {

class Panels {
public:
  Panels(const engine::Context& context, GLFWwindow* window, const engine::Presenter& presenter);
  ~Panels();
  Panels(const Panels&) = delete;
  Panels& operator=(const Panels&) = delete;

  void newFrame();
  static void record(VkCommandBuffer cmd);

private:
  const engine::Context& mContext;
  VkDescriptorPool mPool = VK_NULL_HANDLE;
};

} // namespace hs::app
