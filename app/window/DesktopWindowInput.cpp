#include "DesktopWindow.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include <imgui.h>

#include "HairRenderer.h"
#include "StrokeCapture.h"
#include "TabletInput.h"
#include "TabletMapping.h"
#include "WispPicking.h"

namespace hs::app {

namespace {

constexpr float kForceStrength = 150.0f;  // a force stroke drawn in physics mode, scene units / s^2
constexpr float kForceDuration = 0.5f;    // seconds a drawn gust lasts

} // namespace

void DesktopWindow::onKey(int key, int mods) {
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

void DesktopWindow::onScroll(double dy) {
  const auto held = [this](int left, int right) {
    return glfwGetKey(mWindow, left) == GLFW_PRESS || glfwGetKey(mWindow, right) == GLFW_PRESS;
  };
  if (held(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT)) {
    mMouse.wheelPressure(dy);
    return;
  }
  if (held(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL)) {
    mMouse.wheelTilt(dy);
    return;
  }
  safely({InputEvent::Kind::Zoom, {}, 0.5f, static_cast<float>(dy), {}});
}

void DesktopWindow::safely(const InputEvent& e) {
  try {
    handle(e);
  } catch (const std::exception& err) {
    std::cerr << "hairsketch: " << err.what() << "\n";
  }
}

void DesktopWindow::openTablet() {
  const auto log = [](const std::string& message) { std::cout << "tablet: " << message << "\n"; };
  std::unique_ptr<input::TabletInput> tablet = input::openTabletInput(mOptions.tablet, log);
  if (!tablet) return; // the mouse it is
  if (mOptions.recordTablet) tablet->startRecording();
  std::cout << "tablet: " << tablet->device().name() << "\n";
  mTablet = std::make_unique<input::TabletThread>(std::move(tablet), log);
}

void DesktopWindow::pollTablet() {
  if (!mTablet || !mTabletConnected) return;
  const VkExtent2D e = mPresenter.extent();
  const input::TabletMapping mapping(mTablet->aspect(), e.width, e.height);
  const input::TabletThread::Arrived arrived = mTablet->take();
  if (arrived.latest && !arrived.latest->inRange) mPen.reset();
  if (arrived.latest && arrived.latest->inRange) {
    const input::WindowPoint p = mapping.toWindow(arrived.latest->x, arrived.latest->y);
    mPen = PenCursor{{static_cast<float>(p.x), static_cast<float>(p.y)}, arrived.latest->pressure,
                     arrived.latest->tip, {arrived.latest->tiltX, arrived.latest->tiltY}};
  }
  for (const input::StrokeEvent& s : arrived.events) {
    const input::WindowPoint p = mapping.toWindow(s.sample.x, s.sample.y);
    InputEvent ev;
    ev.kind = s.kind == input::StrokeEventKind::Begin      ? InputEvent::Kind::Down
              : s.kind == input::StrokeEventKind::Continue ? InputEvent::Kind::Move
                                                           : InputEvent::Kind::Up;
    ev.position = {static_cast<float>(p.x), static_cast<float>(p.y)};
    ev.pressure = s.sample.pressure;
    ev.tilt = glm::vec2(s.sample.tiltX, s.sample.tiltY);
    safely(ev);
  }
  if (!arrived.connected) {
    mTabletConnected = false;
    mPen.reset();
    if (mStroke) finishStroke(); // a stroke its reading left open ends where it got to
    std::cout << "tablet: disconnected; the mouse draws\n";
  }
}

bool DesktopWindow::followWindowSize() {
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

void DesktopWindow::pollMouse() {
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(mWindow, &x, &y);
  const glm::vec2 p(static_cast<float>(x), static_cast<float>(y));
  // With a tablet the pen draws (its kernel driver also moves the pointer: that press is not a
  // second stroke).
  const bool left = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && !(mTablet && mTabletConnected);
  const bool right = glfwGetMouseButton(mWindow, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  // Pressure from the panel or the modifiers (no tablet): Shift presses hard, Alt lightly. The
  // mouse's events carry no tilt: their samples take the mouse tilt (strokeSample).
  const float pressure = mMouse.pressure(glfwGetKey(mWindow, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS,
                                         glfwGetKey(mWindow, GLFW_KEY_LEFT_ALT) == GLFW_PRESS);
  const bool overPanel = ImGui::GetIO().WantCaptureMouse && !mStroke && !mOrbiting;
  mMouseCursor = {p, !overPanel && !(mTablet && mTabletConnected) && mMode == Mode::Sketch &&
                         glfwGetWindowAttrib(mWindow, GLFW_HOVERED) == GLFW_TRUE,
                  pressure};
  // A press on a panel belongs to the panel.
  if (overPanel) {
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

void DesktopWindow::playScript() {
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

void DesktopWindow::handle(const InputEvent& e) {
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
  case K::Mark: mPhase = e.text; break;
  case K::MouseTilt: mMouse.setTilt(e.amount); break;
  case K::Quit: mQuit = true; break;
  }
}

void DesktopWindow::addSample(const InputEvent& e) {
  const double time = mScript ? static_cast<double>(mStroke->samples.size()) * 0.01
                               : std::chrono::duration<double>(std::chrono::steady_clock::now() - mStrokeStart).count();
  const compute::StrokeSample s = strokeSample(e, mMouse, time);
  if (!mStroke->samples.empty() && glm::distance(mStroke->samples.back().screen, s.screen) < 1.0f) return;
  mStroke->samples.push_back(s);
}

void DesktopWindow::finishStroke() {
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

compute::WispDesc DesktopWindow::newWisp() const {
  compute::WispDesc wisp;
  wisp.strandCount = static_cast<std::uint32_t>(std::clamp(mNewStrands, 1, 20000));
  wisp.seed = static_cast<std::uint32_t>(mDocument.revision() * 2654435761u + 17u);
  return wisp;
}

void DesktopWindow::updateLiveWisp() {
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

void DesktopWindow::showLiveWisp(const compute::CapturedWisp& captured) {
  const compute::Scene& scene = mDocument.scene();
  const compute::WispDesc desc = newWisp();
  const compute::WispStyle style{desc.strandCount, desc.thicknessRoot, desc.thicknessTip, desc.thicknessJitter,
                                 desc.seed};
  HairRenderer& renderer = *mFrame3d->renderer();
  if (!mLive || mLive->strandCount() != style.strandCount) {
    renderer.setLiveHair(nullptr, nullptr); // before the buffers it draws go
    mLive.reset();
    mLive = std::make_unique<LiveWisp>(mContext, mPatch, *mPrepared->distance,
                                       RenderedFrame::renderCollisionMargin(*mPrepared),
                                       compute::formationSettings(scene), captured, style);
  } else {
    mLive->update(captured, style);
  }
  renderer.setLiveHair(&mLive->buffers(), &mLive->layout());
  mLiveShown = true;
}

void DesktopWindow::prepareLiveWisp() {
  if (mLive || mMode == Mode::Physics || !mPrepared || !mFrame3d) return;
  const compute::WispDesc desc = newWisp();
  const compute::WispStyle style{desc.strandCount, desc.thicknessRoot, desc.thicknessTip, desc.thicknessJitter,
                                 desc.seed};
  // A short wisp standing on the middle of the scalp, replaced by the stroke's first capture.
  compute::CapturedWisp placeholder;
  placeholder.rootUV = {0.5f, 0.5f};
  const glm::vec3 root = mPatch.position(placeholder.rootUV);
  placeholder.points = {{root, 0.0f, 0.0f}, {root + 0.01f * mPatch.normal(placeholder.rootUV), 0.0f, 0.0f}};
  mLive = std::make_unique<LiveWisp>(mContext, mPatch, *mPrepared->distance, RenderedFrame::renderCollisionMargin(*mPrepared),
                                     compute::formationSettings(mDocument.scene()), placeholder, style);
  mContext.submitAndWait([&](VkCommandBuffer cmd) { mLive->record(cmd, nullptr); });
}

void DesktopWindow::hideLiveWisp() {
  if (mLiveShown && mFrame3d) mFrame3d->renderer()->setLiveHair(nullptr, nullptr);
  mLiveShown = false;
  mLiveSamples = 0;
}

const std::vector<compute::CapturedWisp>* DesktopWindow::editedSkeletons() const {
  if (!mPrepared || mPrepared->keyFrames || mBuiltRevision != mDocument.revision()) return nullptr;
  return &mPrepared->wisps;
}

void DesktopWindow::pick(glm::vec2 pixel) {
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
  const auto picked = pickWisp(skeletons, camera(), *mHead, pixel);
  if (!picked) {
    mSelected = -1; // nothing selected: Delete deletes nothing
    std::cout << "no wisp at (" << pixel.x << ", " << pixel.y << ")\n";
    return;
  }
  mSelected = static_cast<int>(*picked);
  std::cout << "wisp " << *picked << " selected\n";
}

} // namespace hs::app
