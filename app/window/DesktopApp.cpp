#include "DesktopApp.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <nlohmann/json.hpp>

#include "Barriers.h"
#include "Context.h"
#include "DemoScene.h"
#include "HairRenderer.h"
#include "HeadDistanceField.h"
#include "LiveWisp.h"
#include "OfflineFrame.h"
#include "PngFile.h"
#include "PreparedScene.h"
#include "InputScript.h"
#include "OrbitView.h"
#include "SceneDocument.h"
#include "SceneFile.h"
#include "TabletInput.h"
#include "TabletThread.h"
#include "TabletMapping.h"
#include "StrokeCapture.h"
#include "Panels.h"
#include "Presenter.h"
#include "WispPicking.h"
#include "VulkanCheck.h"

namespace hs::app {
namespace {

VkSurfaceKHR createSurface(const engine::Context& context, GLFWwindow* window) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  HS_VK(glfwCreateWindowSurface(context.instance(), window, nullptr, &surface));
  return surface;
}

VkExtent2D framebufferExtent(GLFWwindow* window) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  return {static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)};
}

constexpr auto kAutosaveInterval = std::chrono::milliseconds(1000); // at most this long between an edit and its autosave
constexpr float kForceStrength = 150.0f;  // a force stroke drawn in physics mode, scene units / s^2
constexpr float kForceDuration = 0.5f;    // seconds a drawn gust lasts

enum class Mode { Sketch, Physics, KeyFrames };

const char* modeName(Mode m) {
  switch (m) {
  case Mode::Sketch: return "sketch";
  case Mode::Physics: return "physics";
  case Mode::KeyFrames: return "key frames";
  }
  return "";
}


// What the capture head and the live wisp were made from: when it changes, they are made again.
struct HeadPrint {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
  std::size_t vertices = 0;
  glm::vec3 patchMiddle{0.0f};
  glm::vec3 patchCorner{0.0f};
  std::uint32_t samplesPerSegment = 0;
  float spiralStep = 0.0f;
  float fuzzinessRadius = 0.0f;
  std::uint32_t distanceResolution = 0;
  bool operator==(const HeadPrint&) const = default;
};

// What a picture of the hairstyle at rest depends on, besides the document (its revision).
struct PictureState {
  glm::vec3 eye{0.0f};
  glm::vec3 target{0.0f};
  float fovYDegrees = 0.0f;
  glm::uvec2 size{0};
  std::uint64_t revision = UINT64_MAX;
  bool live = false;
  std::size_t liveSamples = 0;
  bool operator==(const PictureState&) const = default;
  // The same head and hairstyle seen the same way (the live wisp aside).
  bool sameBackground(const PictureState& o) const {
    return eye == o.eye && target == o.target && fovYDegrees == o.fovYDegrees && size == o.size &&
           revision == o.revision;
  }
};

class DesktopApp {
public:
  DesktopApp(const DesktopOptions& options, const DeviceOptions& device, GLFWwindow* window)
      : mOptions(options), mWindow(window), mContext(makeWindowContext(device)),
        mPresenter(mContext, createSurface(mContext, window), framebufferExtent(window), options.vsync), mDocument(initialScene(options), options.scene, recoveryOf(options)),
        mHead(compute::loadHead(mDocument.scene().head)), mPatch(compute::ScalpPatch::fit(*mHead, mDocument.scene().head.scalp)),
        mPanels(mContext, window, mPresenter) {
    if (options.recover) {
      mDocument.replace(compute::loadScene(mDocument.recoveryPath()), "open recovery");
      std::cout << "recovered: " << mDocument.recoveryPath().string() << "\n";
    } else if (std::filesystem::exists(mDocument.recoveryPath())) {
      std::cout << "unsaved work from an earlier session is in " << mDocument.recoveryPath().string()
                << ": press R (or start with --recover) to open it\n";
    }
    mView = OrbitView::lookingAs(mDocument.scene().render.camera);
    if (options.script) mScript = loadScript(*options.script);
    const bool cpu = mContext.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    mSamples = static_cast<VkSampleCountFlagBits>(options.samples ? options.samples : cpu ? 1u : 8u);
    std::cout << "device: " << mContext.properties().deviceName << "\n";
    openTablet();
  }

  ~DesktopApp() {
    if (!mTablet) return;
    const std::unique_ptr<input::TabletInput> tablet = mTablet->stop();
    if (tablet->recording() && mOptions.recordTablet) {
      try {
        input::writeRecording(*mOptions.recordTablet, tablet->stopRecording());
        std::cout << "tablet recording: " << mOptions.recordTablet->string() << "\n";
      } catch (const std::exception& e) {
        std::cerr << "hairsketch: " << e.what() << "\n";
      }
    }
  }

  int run() {
    while (!glfwWindowShouldClose(mWindow) && !mQuit) {
      glfwPollEvents();
      if (!followWindowSize()) {
        glfwWaitEvents(); // minimised: nothing to draw until the window comes back
        continue;
      }
      pollTablet();
      pollMouse();
      playScript();
      rebuildIfChanged();
      updateLiveWisp();
      drawFrame();
      mDocument.autosave(std::chrono::steady_clock::now(), kAutosaveInterval);
      ++mFrame;
    }
    mDocument.close();
    return mScriptFailed ? 1 : 0;
  }

  void onKey(int key, int mods) {
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0;
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    std::string name;
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) name = std::string(1, static_cast<char>('a' + (key - GLFW_KEY_A)));
    else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) name = std::string(1, static_cast<char>('0' + (key - GLFW_KEY_0)));
    else if (key == GLFW_KEY_DELETE) name = "delete";
    else if (key == GLFW_KEY_SPACE) name = "space";
    else if (key == GLFW_KEY_ESCAPE) name = "escape";
    else if (key == GLFW_KEY_EQUAL || key == GLFW_KEY_KP_ADD) name = "+";
    else if (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT) name = "-";
    else return;
    safely({InputEvent::Kind::Key, {}, 0.5f, 0.0f, std::string(ctrl ? "ctrl+" : "") + (shift ? "shift+" : "") + name});
  }
  // The wheel zooms; with Shift it sets the mouse's pen pressure (no tablet), 5 % a step.
  void onScroll(double dy) {
    if (glfwGetKey(mWindow, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(mWindow, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS) {
      mMousePressure = std::clamp(mMousePressure + 0.05f * static_cast<float>(dy), 0.0f, 1.0f);
      return;
    }
    safely({InputEvent::Kind::Zoom, {}, 0.5f, static_cast<float>(dy), {}});
  }

  // From GLFW's callbacks: nothing may be thrown through its C code.
  void safely(const InputEvent& e) {
    try {
      handle(e);
    } catch (const std::exception& err) {
      std::cerr << "hairsketch: " << err.what() << "\n";
    }
  }

private:
  static engine::Context makeWindowContext(const DeviceOptions& device) {
    engine::ContextOptions options;
    options.deviceFilter = device.device;
    options.validation = device.validation;
    options.swapchain = true;
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw std::runtime_error("GLFW found no Vulkan surface support for this display");
    for (std::uint32_t i = 0; i < count; ++i) options.instanceExtensions.emplace_back(names[i]);
    return engine::Context(options);
  }
  static compute::Scene initialScene(const DesktopOptions& o) {
    if (o.scene) return compute::loadScene(*o.scene);
    if (o.blank) {
      compute::Scene scene = compute::makeDemoScene();
      scene.wisps.clear();
      scene.forceStrokes.clear();
      return scene;
    }
    return compute::makeDemoScene();
  }
  static std::filesystem::path recoveryOf(const DesktopOptions& o) {
    return o.recovery ? *o.recovery : defaultRecoveryPath(o.scene);
  }

  compute::Camera camera() const {
    const VkExtent2D e = mPresenter.extent();
    return mView.camera(static_cast<int>(e.width), static_cast<int>(e.height));
  }

  void openTablet() {
    const auto log = [](const std::string& message) { std::cout << "tablet: " << message << "\n"; };
    std::unique_ptr<input::TabletInput> tablet = input::openTabletInput(mOptions.tablet, log);
    if (!tablet) return; // the mouse it is
    if (mOptions.recordTablet) tablet->startRecording();
    std::cout << "tablet: " << tablet->device().name() << "\n";
    mTablet = std::make_unique<input::TabletThread>(std::move(tablet), log);
  }

  // The pen's reports since the last frame (read on the tablet's thread) become the same events as
  // the mouse's: its pressure sets closeness and its tilt fuzziness, exactly as in a scene file's
  // strokes.
  void pollTablet() {
    if (!mTablet || !mTabletConnected) return;
    const VkExtent2D e = mPresenter.extent();
    const input::TabletMapping mapping(mTablet->aspect(), e.width, e.height);
    const input::TabletThread::Arrived arrived = mTablet->take();
    if (arrived.latest && !arrived.latest->inRange) mPen.reset();
    if (arrived.latest && arrived.latest->inRange) {
      const input::WindowPoint p = mapping.toWindow(arrived.latest->x, arrived.latest->y);
      mPen = PenCursor{{static_cast<float>(p.x), static_cast<float>(p.y)}, arrived.latest->pressure,
                       arrived.latest->tip};
    }
    for (const input::StrokeEvent& s : arrived.events) {
      const input::WindowPoint p = mapping.toWindow(s.sample.x, s.sample.y);
      InputEvent ev;
      ev.kind = s.kind == input::StrokeEventKind::Begin      ? InputEvent::Kind::Down
                : s.kind == input::StrokeEventKind::Continue ? InputEvent::Kind::Move
                                                             : InputEvent::Kind::Up;
      ev.position = {static_cast<float>(p.x), static_cast<float>(p.y)};
      ev.pressure = s.sample.pressure;
      ev.tiltX = s.sample.tiltX;
      ev.tiltY = s.sample.tiltY;
      safely(ev);
    }
    if (!arrived.connected) {
      mTabletConnected = false;
      mPen.reset();
      if (mStroke) finishStroke(); // a stroke its reading left open ends where it got to
      std::cout << "tablet: disconnected; the mouse draws\n";
    }
  }

  // Recreates the swapchain when the window's framebuffer changed size (the picture follows in
  // rebuildIfChanged). False while it has no area.
  bool followWindowSize() {
    int w = 0, h = 0;
    glfwGetFramebufferSize(mWindow, &w, &h);
    if (w <= 0 || h <= 0) return false;
    // Once per change: the surface may give the swapchain another extent than asked.
    if (glm::ivec2(w, h) != mWindowPixels && mWindowPixels != glm::ivec2(0)) {
      mPresenter.resize({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
      std::cout << "window: " << w << "x" << h << "\n";
    }
    mWindowPixels = {w, h};
    return true;
  }

  void pollMouse() {
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(mWindow, &x, &y);
    const glm::vec2 p(static_cast<float>(x), static_cast<float>(y));
    // With a tablet the pen draws (its kernel driver also moves the pointer: that press is not a
    // second stroke).
    const bool left = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && !(mTablet && mTabletConnected);
    const bool right = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    // Pressure from the modifiers (no tablet): Shift presses hard, Alt lightly.
    float pressure = mMousePressure;
    if (glfwGetKey(mWindow, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS) pressure = 0.9f;
    if (glfwGetKey(mWindow, GLFW_KEY_LEFT_ALT) == GLFW_PRESS) pressure = 0.2f;
    // A press on a panel belongs to the panel.
    if (ImGui::GetIO().WantCaptureMouse && !mStroke && !mOrbiting) {
      mMouseLeft = left;
      mMouseRight = right;
      return;
    }
    // Ctrl+click selects the wisp under the pointer instead of drawing.
    const bool ctrl = glfwGetKey(mWindow, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                      glfwGetKey(mWindow, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
    if (left && !mMouseLeft && ctrl) mPicking = true;
    if (mPicking) {
      if (!left) mPicking = false;
      if (left && !mMouseLeft) handle({InputEvent::Kind::Pick, p, pressure, 0.0f, {}});
    } else if (left && !mMouseLeft) {
      handle({InputEvent::Kind::Down, p, pressure, 0.0f, {}});
    } else if (left) {
      handle({InputEvent::Kind::Move, p, pressure, 0.0f, {}});
    } else if (mMouseLeft) {
      handle({InputEvent::Kind::Up, p, pressure, 0.0f, {}});
    }
    if (right && !mMouseRight) handle({InputEvent::Kind::OrbitDown, p, 0.5f, 0.0f, {}});
    else if (right) handle({InputEvent::Kind::Move, p, 0.5f, 0.0f, {}});
    else if (mMouseRight) handle({InputEvent::Kind::OrbitUp, p, 0.5f, 0.0f, {}});
    mMouseLeft = left;
    mMouseRight = right;
  }

  void playScript() {
    if (!mScript) return;
    while (mScriptNext < mScript->events.size() && mScript->events[mScriptNext].first <= mFrame) {
      try {
        handle(mScript->events[mScriptNext].second);
      } catch (const std::exception& e) {
        std::cerr << "hairsketch: script event " << mScriptNext << ": " << e.what() << "\n";
        mScriptFailed = true;
        mQuit = true;
      }
      ++mScriptNext;
    }
    if (mScriptNext == mScript->events.size()) mQuit = true;
  }

  void handle(const InputEvent& e) {
    using K = InputEvent::Kind;
    switch (e.kind) {
    case K::Down:
      mStroke = compute::Stroke{camera(), {}};
      mLiveFailed = false;
      mStrokeStart = std::chrono::steady_clock::now();
      addSample(e);
      break;
    case K::Move:
      if (mOrbiting) {
        mView.drag(e.position - mOrbitFrom);
        mOrbitFrom = e.position;
      } else if (mStroke) {
        addSample(e);
      }
      break;
    case K::Up:
      if (mStroke) {
        addSample(e);
        finishStroke();
      }
      break;
    case K::Pick: pick(e.position); break;
    case K::OrbitDown:
      mOrbiting = true;
      mOrbitFrom = e.position;
      break;
    case K::OrbitUp: mOrbiting = false; break;
    case K::Zoom: mView.zoom(e.amount); break;
    case K::Key: key(e.text); break;
    case K::Resize: glfwSetWindowSize(mWindow, e.size.x, e.size.y); break;
    case K::Screenshot: screenshot(e.text); break;
    case K::Save: save(e.text); break;
    case K::Quit: mQuit = true; break;
    }
  }

  void addSample(const InputEvent& e) {
    compute::StrokeSample s;
    s.screen = e.position;
    s.pressure = e.pressure;
    s.tiltX = std::clamp(e.tiltX, -90.0f, 90.0f);
    s.tiltY = std::clamp(e.tiltY, -90.0f, 90.0f);
    s.time = mScript ? static_cast<double>(mStroke->samples.size()) * 0.01
                     : std::chrono::duration<double>(std::chrono::steady_clock::now() - mStrokeStart).count();
    if (!mStroke->samples.empty() && glm::distance(mStroke->samples.back().screen, s.screen) < 1.0f) return;
    mStroke->samples.push_back(s);
  }

  void finishStroke() {
    compute::Stroke stroke = std::move(*mStroke);
    mStroke.reset();
    hideLiveWisp();
    if (stroke.samples.size() < 2) return;
    if (mMode == Mode::Physics) {
      compute::ForceStrokeDesc force;
      force.stroke = std::move(stroke);
      force.strength = kForceStrength;
      force.startTime = static_cast<float>(mPhysicsFrame) / mDocument.scene().physics.frameRate;
      force.duration = kForceDuration;
      force.depth = compute::ForceStrokeDesc::Depth::Through; // it blows the hair it was drawn over
      mDocument.addForceStroke(std::move(force));
      return;
    }
    compute::WispDesc wisp = newWisp();
    wisp.stroke = std::move(stroke);
    // A stroke that does not start on the scalp is not a wisp: say so and keep the hairstyle.
    try {
      const compute::Scene& scene = mDocument.scene();
      compute::StrokeCapture(*mHead, mPatch, scene.style, scene.capture).capture(*wisp.stroke);
    } catch (const compute::CaptureError& err) {
      std::cout << "stroke ignored: " << err.what() << "\n";
      return;
    }
    mDocument.addWisp(std::move(wisp));
    mSelected = static_cast<int>(mDocument.editedWisps().size()) - 1; // the new wisp is the selected one
    std::cout << "wisp drawn: " << mDocument.scene().wisps.size() << " wisps\n";
  }

  // The wisp the next finished stroke becomes (its stroke aside); the live wisp under the pen is
  // formed from the same, so it looks exactly as the wisp will.
  compute::WispDesc newWisp() const {
    compute::WispDesc wisp;
    wisp.strandCount = static_cast<std::uint32_t>(std::clamp(mNewStrands, 1, 20000));
    wisp.seed = static_cast<std::uint32_t>(mDocument.revision() * 2654435761u + 17u);
    return wisp;
  }

  // While a stroke is drawn (not a force stroke), the hair it will become grows under the pen: the
  // stroke so far is captured on the host and its one wisp formed on the GPU (LiveWisp) each frame
  // new samples arrived. A stroke that does not (yet) start on the scalp shows as a line only.
  void updateLiveWisp() {
    if (!mStroke || mMode == Mode::Physics || mStroke->samples.size() < 2 || mLiveFailed) return;
    const std::size_t samples = mStroke->samples.size();
    if (samples == mLiveSamples) return; // nothing new since the last capture
    const compute::Scene& scene = mDocument.scene();
    compute::CapturedWisp captured;
    try {
      captured = compute::StrokeCapture(*mHead, mPatch, scene.style, scene.capture).capture(*mStroke);
    } catch (const compute::CaptureError&) {
      hideLiveWisp();
      mLiveSamples = samples; // not on the scalp (yet): tried again when the stroke grows
      return;
    }
    mLiveSamples = samples;
    try {
      showLiveWisp(captured);
    } catch (const std::exception& e) {
      // The stroke is still captured when the pen lifts; only its preview is missing.
      hideLiveWisp();
      mLiveFailed = true;
      std::cerr << "hairsketch: the stroke cannot be shown while drawn: " << e.what() << "\n";
    }
  }

  void showLiveWisp(const compute::CapturedWisp& captured) {
    const compute::Scene& scene = mDocument.scene();
    const compute::WispDesc desc = newWisp();
    const compute::WispStyle style{desc.strandCount, desc.thicknessRoot, desc.thicknessTip, desc.thicknessJitter,
                                   desc.seed};
    HairRenderer& renderer = *mFrame3d->renderer();
    if (!mLive || mLive->strandCount() != style.strandCount) {
      renderer.setLiveHair(nullptr, nullptr); // before the buffers it draws go
      mLive.reset();
      mLive = std::make_unique<LiveWisp>(mContext, mPatch, *mPrepared->distance,
                                         OfflineFrame::renderCollisionMargin(*mPrepared),
                                         compute::formationSettings(scene), captured, style);
    } else {
      mLive->update(captured, style);
    }
    renderer.setLiveHair(&mLive->buffers(), &mLive->layout());
    mLiveShown = true;
  }

  void hideLiveWisp() {
    if (mLiveShown && mFrame3d) mFrame3d->renderer()->setLiveHair(nullptr, nullptr);
    mLiveShown = false;
    mLiveSamples = 0;
  }

  // The wisps strokes edit, as the prepared scene captured them (at rest), one for one with
  // editedWisps(): null when the picture is a key-frame timeline (its wisps are tracks).
  const std::vector<compute::CapturedWisp>* editedSkeletons() const {
    if (!mPrepared || mPrepared->keyFrames || mBuiltRevision != mDocument.revision()) return nullptr;
    return &mPrepared->wisps;
  }

  void pick(glm::vec2 pixel) {
    rebuildIfChanged(); // the wisps as they are now
    const std::vector<compute::CapturedWisp>* wisps = editedSkeletons();
    if (!wisps || mMode != Mode::Sketch) {
      std::cout << "wisps are selected in sketch mode (key 1)\n";
      return;
    }
    std::vector<std::vector<glm::vec3>> skeletons;
    for (const compute::CapturedWisp& w : *wisps) {
      std::vector<glm::vec3>& points = skeletons.emplace_back();
      for (const compute::CapturedPoint& p : w.points) points.push_back(p.position);
    }
    const auto picked = pickWisp(skeletons, camera(), mHead->mesh(), pixel);
    if (!picked) {
      mSelected = -1; // nothing selected: Delete deletes nothing
      std::cout << "no wisp at (" << pixel.x << ", " << pixel.y << ")\n";
      return;
    }
    mSelected = static_cast<int>(*picked);
    std::cout << "wisp " << *picked << " selected\n";
  }

  void key(const std::string& k) {
    if (k == "ctrl+z") {
      if (mDocument.undo()) std::cout << "undo\n";
    } else if (k == "ctrl+y" || k == "ctrl+shift+z") {
      if (mDocument.redo()) std::cout << "redo\n";
    } else if (k == "ctrl+s") {
      save(mDocument.path() ? mDocument.path()->string() : "hairsketch-scene.json");
    } else if (k == "1") {
      setMode(Mode::Sketch);
    } else if (k == "2") {
      setMode(Mode::Physics);
    } else if (k == "3") {
      setMode(Mode::KeyFrames);
    } else if (k == "k") {
      std::cout << "key frame " << mDocument.addKeyFrame(24) << " added\n";
    } else if (k == "space") {
      mPaused = !mPaused;
    } else if (k == "delete") {
      const std::size_t count = mDocument.editedWisps().size();
      if (mSelected >= 0 && count > 0) {
        const auto index = static_cast<std::size_t>(std::min(mSelected, static_cast<int>(count) - 1));
        mDocument.removeWisp(index);
        mSelected = -1;
        std::cout << "wisp " << index << " deleted\n";
      }
    } else if (k == "r") {
      if (std::filesystem::exists(mDocument.recoveryPath()))
        mDocument.replace(compute::loadScene(mDocument.recoveryPath()), "open recovery");
    } else if (k == "escape" || k == "q") {
      mQuit = true;
    }
  }

  void setMode(Mode m) {
    if (m == mMode) return;
    mMode = m;
    mStroke.reset(); // a stroke half drawn in one mode is not finished in another
    hideLiveWisp();
    mBuiltRevision = UINT64_MAX; // rebuild: the animation starts again from rest
    std::cout << "mode: " << modeName(m) << "\n";
  }

  void save(const std::string& path) {
    try {
      mDocument.save(path);
      std::cout << "saved: " << path << "\n";
    } catch (const std::exception& e) {
      std::cerr << "hairsketch: save failed, the previous file is untouched: " << e.what() << "\n";
      if (mScript) mScriptFailed = true;
    }
  }

  void rebuildIfChanged() {
    const VkExtent2D e = mPresenter.extent();
    if (mBuiltRevision == mDocument.revision() && mFrameSize == glm::uvec2(e.width, e.height)) return;
    hideLiveWisp(); // the renderer it was drawn by goes
    mFrame3d.reset();
    mPrepared.reset();
    mFormed = false;
    mBuiltRevision = mDocument.revision();
    mFrameSize = {e.width, e.height};
    mPhysicsFrame = 0;
    // Sketch mode shows the hairstyle strokes edit: with key frames, the last key at rest.
    mViewScene = mDocument.scene();
    if (mMode == Mode::Sketch && mViewScene.keyFrames.enabled()) {
      mViewScene.wisps = mDocument.editedWisps();
      mViewScene.keyFrames = {};
    }
    try {
      mPrepared = std::make_unique<compute::PreparedScene>(compute::prepareScene(mViewScene, "scene"));
      const bool animate = mMode == Mode::Physics || (mMode == Mode::KeyFrames && mPrepared->keyFrames);
      // At rest the picture of the hairstyle is kept, and a stroke being drawn is drawn over it.
      mFrame3d = std::make_unique<OfflineFrame>(mContext, *mPrepared, mViewScene,
                                                PictureOptions{mFrameSize, mSamples, false, !animate}, animate);
    } catch (const std::exception& e) {
      mFrame3d.reset();
      mPrepared.reset();
      takeBack(e);
      return;
    }
    followHead();
    if (mGood.revision == UINT64_MAX) {
      const VkSampleCountFlagBits samples = mFrame3d->renderer()->samples(); // as the device allows
      std::cout << "picture: " << samples << " sample" << (samples > 1 ? "s" : "") << " per pixel\n";
    }
    mGood = {mDocument.revision(), mMode};
    mTookBack = false;
  }

  // What could not be built is taken back once, and said why: an edit the GPU cannot take (more
  // hair than a buffer holds, say) is undone, a mode that cannot show the hairstyle is left for the
  // one before. Anything else (the scene as it was opened, a window too large) is the caller's.
  void takeBack(const std::exception& e) {
    const bool built = mGood.revision != UINT64_MAX;
    if (!built || mTookBack) throw;
    mTookBack = true;
    if (mDocument.revision() != mGood.revision && mDocument.canUndo()) {
      const std::string what = mDocument.undoName();
      mDocument.undo();
      std::cerr << "hairsketch: \"" << what << "\" was taken back: " << e.what() << "\n";
    } else if (mMode != mGood.mode) {
      std::cerr << "hairsketch: " << modeName(mMode) << " mode cannot show this hairstyle: " << e.what() << "\n";
      mMode = mGood.mode;
      mBuiltRevision = UINT64_MAX;
    } else {
      throw;
    }
    rebuildIfChanged();
  }

  // Strokes are captured on the document's head: when another scene came in (a recovery opened,
  // say) with another head or scalp, the capture head follows and the live wisp is made anew.
  void followHead() {
    const compute::Head& head = *mPrepared->head;
    const HeadPrint print{head.skull().center, head.skull().radius, head.mesh().positions.size(),
                          mPrepared->patch.position({0.5f, 0.5f}), mPrepared->patch.position({0.1f, 0.9f}),
                          compute::formationSettings(mViewScene).samplesPerSegment,
                          compute::formationSettings(mViewScene).spiralStepRadians,
                          compute::formationSettings(mViewScene).fuzzinessRadius,
                          mViewScene.physics.distanceResolution};
    if (print == mHeadPrint) return;
    if (mHeadPrint.vertices != 0) {
      mHead = compute::loadHead(mDocument.scene().head);
      mPatch = compute::ScalpPatch::fit(*mHead, mDocument.scene().head.scalp);
    }
    mLive.reset();
    mHeadPrint = print;
  }

  // One submission: the frame's compute passes (the simulation or the key frames and the formation
  // when animating; the formation once after each edit; the live wisp), the render, the copy into
  // the swapchain image and the panels.
  void drawFrame() {
    const compute::Scene& scene = mDocument.scene();
    const bool animating = mFrame3d->simulation() || mFrame3d->player();
    const bool forming = !animating && !mFormed;
    const OfflineFrame::ExtraPasses live = [this](VkCommandBuffer cmd, engine::GpuTimer* timer) {
      if (mLiveShown) mLive->record(cmd, timer);
    };
    const compute::Camera view = camera();
    const RenderStyle style = styleOf(scene);
    // At rest, a picture that would come out the same is not drawn again: the frame only copies it
    // and draws the panels (an idle window, or one whose panels are being used, costs no render).
    // While a stroke is drawn, only its wisp is drawn, over the kept picture of the hairstyle.
    const PictureState state{view.eye, view.target, view.fovYDegrees, mFrameSize, mBuiltRevision, mLiveShown,
                             mLiveSamples};
    const bool sameHair = state.sameBackground(mPictureState) && !animating && !forming;
    const bool redrawn = !sameHair || !(state == mPictureState);
    const auto frame = [&](VkCommandBuffer cmd) {
      if (animating) mFrame3d->recordAnimationFrame(cmd, mPhysicsFrame, view, style, live);
      else if (forming) mFrame3d->recordRun(cmd, view, style, live);
      else if (!sameHair) mFrame3d->recordRedraw(cmd, view, style, live); // the hairstyle at rest is formed already
      else if (redrawn) mFrame3d->recordLiveOver(cmd, live);
    };
    const auto now = std::chrono::steady_clock::now();
    mFrameSeconds = std::chrono::duration<double>(now - mLastFrame).count();
    mLastFrame = now;
    mPanels.newFrame();
    panels(); // shows the previous frame's times
    ImGui::Render();
    const HairRenderer& renderer = *mFrame3d->renderer();
    const engine::Presenter::Presented presented =
        mPresenter.present(frame, renderer.pictureImage(), renderer.width(), renderer.height(), &Panels::record);
    if (presented.resize) {
      int w = 0, h = 0;
      glfwGetFramebufferSize(mWindow, &w, &h);
      if (w > 0 && h > 0) mPresenter.resize({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
    }
    if (!presented.submitted) return; // the same frame again next time
    if (!redrawn) return;
    mPictureState = state;
    mTimes = mFrame3d->passTimes();
    if (forming) {
      mFormed = true;
      mFormationTimes = mTimes;
    }
    if (animating) {
      if (!mPaused) ++mPhysicsFrame;
      if (mFrame3d->player() && mPhysicsFrame >= mFrame3d->player()->timeline().frameCount()) mPhysicsFrame = 0;
    }
    double total = 0.0;
    for (const auto& t : mTimes) total += t.milliseconds;
    std::ostringstream title;
    title << "hairsketch - " << modeName(mMode) << " - " << scene.wisps.size() << " wisps - GPU " << std::fixed
          << std::setprecision(1) << total << " ms" << (mDocument.dirty() ? " - unsaved" : "");
    glfwSetWindowTitle(mWindow, title.str().c_str());
  }

  // The window's panels: mode, timings, the new and the selected wisp's style, physics and the
  // key-frame timeline, undo/redo and save. Every change goes through the document (undoable).
  void panels() {
    const compute::Scene& scene = mDocument.scene();
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    // Where the pen is, touching or hovering (a libusb tablet does not move the pointer).
    if (mPen) {
      const ImVec2 at(mPen->position.x, mPen->position.y);
      draw->AddCircle(at, 6.0f, IM_COL32(20, 20, 20, 200), 16, 1.5f);
      if (mPen->touching) draw->AddCircleFilled(at, 2.0f + 4.0f * mPen->pressure, IM_COL32(90, 50, 20, 200));
    }
    // The stroke being drawn, as a line while it has no hair (a force stroke, or one that does not
    // start on the scalp): thicker where it is pressed harder.
    if (mStroke && mStroke->samples.size() >= 2 && !mLiveShown) {
      const ImU32 colour = mMode == Mode::Physics ? IM_COL32(60, 120, 255, 220) : IM_COL32(90, 50, 20, 220);
      for (std::size_t i = 1; i < mStroke->samples.size(); ++i) {
        const compute::StrokeSample& a = mStroke->samples[i - 1];
        const compute::StrokeSample& b = mStroke->samples[i];
        draw->AddLine(ImVec2(a.screen.x, a.screen.y), ImVec2(b.screen.x, b.screen.y), colour, 1.0f + 4.0f * b.pressure);
      }
    }
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("hairsketch");
    int mode = static_cast<int>(mMode);
    ImGui::RadioButton("sketch", &mode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("physics", &mode, 1);
    ImGui::SameLine();
    ImGui::RadioButton("key frames", &mode, 2);
    if (mode != static_cast<int>(mMode)) setMode(static_cast<Mode>(mode));
    ImGui::Text("%.1f fps, %zu wisps, %u strands", mFrameSeconds > 0 ? 1.0 / mFrameSeconds : 0.0, scene.wisps.size(),
                mPrepared ? mPrepared->layout.strandCount() : 0u);
    if (ImGui::CollapsingHeader("GPU time per pass")) {
      for (const auto& t : mTimes) ImGui::Text("%-18s %8.3f ms", t.name.c_str(), t.milliseconds);
      if (mFormed && !mFrame3d->simulation() && !mFrame3d->player()) {
        ImGui::TextDisabled("the hairstyle, when last formed:");
        for (const auto& t : mFormationTimes)
          if (t.name != "render") ImGui::TextDisabled("%-18s %8.3f ms", t.name.c_str(), t.milliseconds);
      }
    }
    if (ImGui::CollapsingHeader("Sketch", ImGuiTreeNodeFlags_DefaultOpen)) {
      ImGui::SliderFloat("mouse pressure", &mMousePressure, 0.0f, 1.0f);
      ImGui::InputInt("strands (new wisps)", &mNewStrands);
      mNewStrands = std::clamp(mNewStrands, 1, 20000);
      const std::vector<compute::WispDesc>& wisps = mDocument.editedWisps();
      if (!wisps.empty() && mSelected < 0) {
        ImGui::TextDisabled("no wisp selected: Ctrl+click one");
        if (ImGui::Button("select the last wisp")) mSelected = static_cast<int>(wisps.size()) - 1;
      }
      if (!wisps.empty() && mSelected >= 0) {
        mSelected = std::min(mSelected, static_cast<int>(wisps.size()) - 1);
        const auto index = static_cast<std::size_t>(mSelected);
        ImGui::TextDisabled("Ctrl+click a wisp to select it");
        if (const std::size_t keys = scene.keyFrames.keys.size())
          ImGui::TextDisabled("strokes edit key %zu (key frames: the last key)", keys);
        // The selected wisp's skeleton, over the picture (in sketch mode, where it is at rest).
        const std::vector<compute::CapturedWisp>* skeletons = editedSkeletons();
        if (mMode == Mode::Sketch && skeletons && index < skeletons->size()) {
          const compute::Camera view = camera();
          const std::vector<compute::CapturedPoint>& points = (*skeletons)[index].points;
          for (std::size_t i = 1; i < points.size(); ++i) {
            const glm::vec2 a = view.project(points[i - 1].position), b = view.project(points[i].position);
            draw->AddLine(ImVec2(a.x, a.y), ImVec2(b.x, b.y), IM_COL32(255, 200, 40, 200), 1.5f);
          }
        }
        // Taken again when another wisp is chosen or the document changed (an undo, say).
        if (ImGui::SliderInt("wisp", &mSelected, 0, static_cast<int>(wisps.size()) - 1) || mSelectedFor != index ||
            mEditedRevision != mDocument.revision()) {
          mSelectedFor = static_cast<std::size_t>(mSelected);
          mEditedRevision = mDocument.revision();
          mEdited = wisps[mSelectedFor];
          if (!mEdited.style) mEdited.style = scene.style;
        }
        // Each field is one undoable step when its edit ends.
        bool commit = false;
        int strands = static_cast<int>(mEdited.strandCount);
        ImGui::InputInt("its strands", &strands);
        mEdited.strandCount = static_cast<std::uint32_t>(std::clamp(strands, 1, 20000));
        commit |= ImGui::IsItemDeactivatedAfterEdit();
        float mm[2] = {1000.0f * mEdited.thicknessRoot, 1000.0f * mEdited.thicknessTip};
        ImGui::SliderFloat2("width root/tip (mm)", mm, 0.05f, 5.0f);
        mEdited.thicknessRoot = mm[0] / 1000.0f;
        mEdited.thicknessTip = mm[1] / 1000.0f;
        commit |= ImGui::IsItemDeactivatedAfterEdit();
        compute::StyleCurve& closeness = mEdited.style->pressureToCloseness;
        float spread[2] = {1000.0f * closeness.outputMin, 1000.0f * closeness.outputMax};
        ImGui::SliderFloat2("pressure -> closeness (x1000)", spread, 0.0f, 5.0f);
        closeness.outputMin = spread[0] / 1000.0f;
        closeness.outputMax = std::max(spread[1], spread[0]) / 1000.0f;
        commit |= ImGui::IsItemDeactivatedAfterEdit();
        ImGui::SliderFloat("closeness gamma", &closeness.gamma, 0.2f, 5.0f);
        commit |= ImGui::IsItemDeactivatedAfterEdit();
        compute::StyleCurve& fuzz = mEdited.style->tiltToFuzziness;
        ImGui::SliderFloat("tilt -> fuzziness (max)", &fuzz.outputMax, 0.0f, 1.0f);
        commit |= ImGui::IsItemDeactivatedAfterEdit();
        if (commit) mDocument.replaceWisp(index, mEdited, "change wisp style");
        if (ImGui::Button("delete wisp")) {
          mDocument.removeWisp(index);
          mSelectedFor = SIZE_MAX;
          mSelected = -1;
        }
      }
    }
    if (ImGui::CollapsingHeader("Physics")) {
      if (ImGui::Button(mPaused ? "play" : "pause")) mPaused = !mPaused;
      ImGui::SameLine();
      if (ImGui::Button("reset")) mPhysicsFrame = 0;
      ImGui::Text("%zu force strokes (draw in physics mode)", scene.forceStrokes.size());
    }
    if (ImGui::CollapsingHeader("Key frames")) {
      const std::size_t keys = scene.keyFrames.keys.size();
      ImGui::Text("%zu keys after key 0", keys);
      if (ImGui::Button("add key (copy)")) mDocument.addKeyFrame(24);
      ImGui::SameLine();
      if (ImGui::Button("delete last key")) mDocument.removeLastKeyFrame();
      // Any key again at the end (a timeline that comes back to an earlier pose).
      mCopyKey = std::clamp(mCopyKey, 0, static_cast<int>(keys));
      ImGui::SetNextItemWidth(90.0f);
      ImGui::InputInt("##copykey", &mCopyKey);
      ImGui::SameLine();
      if (ImGui::Button("copy this key to the end")) mDocument.copyKeyFrame(static_cast<std::size_t>(mCopyKey), 24);
      if (keys > 0) {
        int n = static_cast<int>(scene.keyFrames.keys.back().inbetweens);
        ImGui::InputInt("in-betweens (last key)", &n);
        if (ImGui::IsItemDeactivatedAfterEdit())
          mDocument.setInbetweens(keys, static_cast<std::uint32_t>(std::clamp(n, 1, 10000)));
      }
      if (mFrame3d && mFrame3d->player()) {
        int frame = static_cast<int>(mPhysicsFrame);
        if (ImGui::SliderInt("frame", &frame, 0, static_cast<int>(mFrame3d->player()->timeline().frameCount()) - 1))
          mPhysicsFrame = static_cast<std::uint32_t>(frame);
      }
    }
    ImGui::BeginDisabled(!mDocument.canUndo());
    if (ImGui::Button("undo")) mDocument.undo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!mDocument.canRedo());
    if (ImGui::Button("redo")) mDocument.redo();
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("save")) save(mDocument.path() ? mDocument.path()->string() : "hairsketch-scene.json");
    ImGui::End();
  }

  void screenshot(const std::string& path) {
    const HairRenderer& r = *mFrame3d->renderer();
    writePng(path, r.readPixels(), r.width(), r.height());
    std::cout << "screenshot: " << path << "\n";
  }

  const DesktopOptions& mOptions;
  GLFWwindow* mWindow;
  engine::Context mContext;
  engine::Presenter mPresenter;
  SceneDocument mDocument;
  std::unique_ptr<compute::Head> mHead; // what strokes are captured on before they become wisps
  compute::ScalpPatch mPatch;
  Panels mPanels;
  compute::Scene mViewScene; // what mPrepared was made from: the document's scene, or in sketch mode its edited key
  std::unique_ptr<compute::PreparedScene> mPrepared;
  std::unique_ptr<OfflineFrame> mFrame3d;
  std::vector<engine::PassTime> mTimes;
  std::vector<engine::PassTime> mFormationTimes; // of the last frame that formed the hairstyle at rest
  bool mFormed = false;                          // the render points hold the current hairstyle at rest
  PictureState mPictureState;                    // of the picture last drawn
  struct Built {
    std::uint64_t revision = UINT64_MAX;
    Mode mode = Mode::Sketch;
  } mGood;                                       // the last document revision and mode that were built
  bool mTookBack = false;                        // takeBack() ran since
  HeadPrint mHeadPrint;                          // of mHead, mPatch and mLive
  std::unique_ptr<LiveWisp> mLive;               // the wisp growing under the pen
  bool mLiveShown = false;
  bool mLiveFailed = false;                      // this stroke's preview could not be made
  std::size_t mLiveSamples = 0;                  // stroke samples the live wisp was formed from
  bool mPicking = false;                         // a Ctrl+click is held
  glm::ivec2 mWindowPixels{0};                   // the framebuffer size last seen
  int mCopyKey = 0;                              // the key "copy this key" copies
  VkSampleCountFlagBits mSamples = VK_SAMPLE_COUNT_8_BIT; // per pixel of the picture
  double mFrameSeconds = 0.0;
  std::chrono::steady_clock::time_point mLastFrame = std::chrono::steady_clock::now();
  float mMousePressure = 0.5f;
  int mNewStrands = 100;
  int mSelected = -1; // the selected wisp of editedWisps(), -1 for none
  std::size_t mSelectedFor = SIZE_MAX; // the wisp mEdited was taken from
  std::uint64_t mEditedRevision = UINT64_MAX; // ... at this document revision
  compute::WispDesc mEdited;
  std::uint64_t mBuiltRevision = UINT64_MAX;
  glm::uvec2 mFrameSize{0};
  Mode mMode = Mode::Sketch;
  bool mPaused = false;
  std::uint32_t mPhysicsFrame = 0;
  std::uint64_t mFrame = 0;
  bool mQuit = false;
  std::optional<RecordedScript> mScript;
  std::size_t mScriptNext = 0;
  bool mScriptFailed = false;
  std::unique_ptr<input::TabletThread> mTablet;
  bool mTabletConnected = true; // until its thread says otherwise (and the window has heard it)
  struct PenCursor {
    glm::vec2 position;
    float pressure;
    bool touching;
  };
  std::optional<PenCursor> mPen; // the tablet pen's latest place in the window
  std::optional<compute::Stroke> mStroke;
  std::chrono::steady_clock::time_point mStrokeStart{};
  bool mMouseLeft = false;
  bool mMouseRight = false;
  bool mOrbiting = false;
  glm::vec2 mOrbitFrom{0.0f};
  OrbitView mView;
};

DesktopApp* appOf(GLFWwindow* window) { return static_cast<DesktopApp*>(glfwGetWindowUserPointer(window)); }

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
    DesktopApp* app = appOf(w);
    if (app && action == GLFW_PRESS && !ImGui::GetIO().WantCaptureKeyboard) app->onKey(key, mods);
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    DesktopApp* app = appOf(w);
    if (app && !ImGui::GetIO().WantCaptureMouse) app->onScroll(dy);
  });
  DesktopApp app(options, device, window);
  glfwSetWindowUserPointer(window, &app);
  const int code = app.run();
  glfwSetWindowUserPointer(window, nullptr);
  return code;
}

} // namespace hs::app
