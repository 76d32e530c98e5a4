#include "DesktopApp.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include <imgui.h>

#include "DesktopWindow.h"

namespace hs::app {
namespace {

DesktopWindow* appOf(GLFWwindow* window) { return static_cast<DesktopWindow*>(glfwGetWindowUserPointer(window)); }

} // namespace

bool displayAvailable() {
  const char* x = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!x || !*x) && (!wayland || !*wayland)) return false;
  if (!glfwInit()) return false;
  const bool vulkan = glfwVulkanSupported() == GLFW_TRUE;
  glfwTerminate();
  return vulkan;
}

int runDesktop(const DesktopOptions& options, const DeviceOptions& device) {
  if (!glfwInit()) throw std::runtime_error("cannot open a window: GLFW could not connect to the display");
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  if (!glfwVulkanSupported()) throw std::runtime_error("cannot open a window: no Vulkan loader for GLFW");
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  GLFWwindow* window = glfwCreateWindow(static_cast<int>(options.size.x), static_cast<int>(options.size.y),
                                        "hairsketch", nullptr, nullptr);
  if (!window) throw std::runtime_error("cannot open a window of " + std::to_string(options.size.x) + "x" +
                                        std::to_string(options.size.y));
  struct Destroy {
    GLFWwindow* w;
    ~Destroy() { glfwDestroyWindow(w); }
  } destroy{window};
  // Set before the panels install theirs, which pass events on to these.
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    DesktopWindow* app = appOf(w);
    if (app && action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard) app->onKey(key, mods);
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    DesktopWindow* app = appOf(w);
    if (app && !ImGui::GetIO().WantCaptureMouse) app->onScroll(dy);
  });
  DesktopWindow app(options, device, window);
  glfwSetWindowUserPointer(window, &app);
  const int code = app.run();
  glfwSetWindowUserPointer(window, nullptr);
  return code;
}

} // namespace hs::app
