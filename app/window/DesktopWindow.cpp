#include "DesktopWindow.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "DemoScene.h"
#include "SceneFile.h"
#include "TabletInput.h"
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

} // namespace

DesktopWindow::DesktopWindow(const DesktopOptions& options, const DeviceOptions& device, GLFWwindow* window)
    : mOptions(options), mWindow(window), mMaxBindingBytes(device.maxBindingBytes()),
      mContext(makeWindowContext(device)),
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
  mSamples = options.samples ? static_cast<VkSampleCountFlagBits>(options.samples) : defaultSamples(mContext);
  mBudget = FrameBudget(options.fps);
  const std::string lod = options.lod.value_or(options.script ? "full" : "auto");
  mLodAuto = lod == "auto";
  if (lod != "auto" && lod != "full") mLodStrands = std::stoull(lod); // checked by the command line
  std::cout << "device: " << mContext.properties().deviceName << "\n";
  openTablet();
}

DesktopWindow::~DesktopWindow() {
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

int DesktopWindow::run() {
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
  if (mOptions.frameReport) {
    mReport.print(std::cout);
    mReport.setCompensation(mCompensation);
    mReport.write(*mOptions.frameReport);
    std::cout << "frame report: " << mOptions.frameReport->string() << "\n";
  }
  return mScriptFailed ? 1 : 0;
}

engine::Context DesktopWindow::makeWindowContext(const DeviceOptions& device) {
  engine::ContextOptions options;
  options.deviceFilter = device.device;
  options.deviceFilterSource = "--device";
  options.validation = device.validation;
  options.swapchain = true;
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw std::runtime_error("GLFW found no Vulkan surface support for this display");
  for (std::uint32_t i = 0; i < count; ++i) options.instanceExtensions.emplace_back(names[i]);
  return engine::Context(options);
}

compute::Scene DesktopWindow::initialScene(const DesktopOptions& o) {
  if (o.scene) return compute::loadScene(*o.scene);
  if (o.blank) {
    compute::Scene scene = compute::makeDemoScene();
    scene.wisps.clear();
    scene.forceStrokes.clear();
    return scene;
  }
  return compute::makeDemoScene();
}

std::filesystem::path DesktopWindow::recoveryOf(const DesktopOptions& o) {
  return o.recovery ? *o.recovery : defaultRecoveryPath(o.scene);
}

compute::Camera DesktopWindow::camera() const {
  const VkExtent2D e = mPresenter.extent();
  return mView.camera(static_cast<int>(e.width), static_cast<int>(e.height));
}

void DesktopWindow::key(const std::string& k) {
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

void DesktopWindow::setMode(Mode m) {
  if (m == mMode) return;
  mMode = m;
  mStroke.reset(); // a stroke half drawn in one mode is not finished in another
  hideLiveWisp();
  mBuiltRevision = UINT64_MAX; // rebuild: the animation starts again from rest
  std::cout << "mode: " << modeName(m) << "\n";
}

void DesktopWindow::save(const std::string& path) {
  try {
    mDocument.save(path);
    std::cout << "saved: " << path << "\n";
  } catch (const std::exception& e) {
    std::cerr << "hairsketch: save failed, the previous file is untouched: " << e.what() << "\n";
    if (mScript) mScriptFailed = true;
  }
}

void DesktopWindow::rebuildIfChanged() {
  const VkExtent2D extent = mPresenter.extent();
  if (mBuiltRevision == mDocument.revision() && mFrameSize == glm::uvec2(extent.width, extent.height)) return;
  hideLiveWisp(); // the renderer it was drawn by goes
  mMeasure.reset(); // it draws the frame's buffers
  mFrame3d.reset();
  mPrepared.reset();
  mFormed = false;
  mBuiltRevision = mDocument.revision();
  mFrameSize = {extent.width, extent.height};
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
    PictureOptions picture{mFrameSize, mSamples, mOptions.primitive};
    picture.keepBackground = !animate;
    picture.reducedBelowFull = mLodAuto; // the frame budget's levels: half the pixels to fill each way
    mFrame3d = std::make_unique<RenderedFrame>(mContext, *mPrepared, mViewScene, picture, animate, mMaxBindingBytes);
  } catch (const std::exception& e) {
    mFrame3d.reset();
    mPrepared.reset();
    if (!takeBack(e)) throw;
    return;
  }
  followHead();
  if (const std::size_t batches = mFrame3d->frame().batches().size(); batches > 1)
    std::cout << "batches: " << batches << " (the hair is split to fit the storage binding limit)\n";
  if (mLodStrands) mLevel = compute::levelFraction(*mLodStrands, mFrame3d->renderer()->strandCount());
  if (mLodAuto && !mCompensation && mFrame3d->frame().motion() != compute::Frame::Motion::Rest) measureCompensationNow();
  if (mLodAuto) mFrame3d->renderer()->setCompensation(mCompensation);
  if (mGood.revision == UINT64_MAX) {
    std::cout << "picture: " << pictureDescription(*mFrame3d->renderer()) << "; level of detail ";
    if (mLodAuto)
      std::cout << "auto, holding " << mOptions.fps << " fps\n";
    else
      std::cout << mFrame3d->renderer()->drawnStrands() << " of " << mFrame3d->renderer()->strandCount()
                << " strands\n";
  }
  mGood = {mDocument.revision(), mMode};
  mTookBack = false;
}

void DesktopWindow::measureCompensationStep(const compute::Camera& view, const RenderStyle& style) {
  if (!mFormed || mFrame3d->frame().motion() != compute::Frame::Motion::Rest) return;
  // Measured for a hairstyle of about as many strands (a wisp more or less changes the widths
  // little): nothing to do.
  const double strands = static_cast<double>(mFrame3d->renderer()->strandCount());
  if (mCompensation && std::abs(strands - mCompensationStrands) <= kRemeasuredChange * mCompensationStrands) return;
  if (!mMeasure) { // made in a frame of its own (its head simplified, its pipelines built), its steps after
    mMeasure = std::make_unique<CompensationMeasure>(mContext, mPrepared->head->mesh(), mFrame3d->hairSources(),
                                                     *mFrame3d->renderer(), view, style, 2.0 * mBudget.targetMs());
    return;
  }
  mMeasure->step();
  if (!mMeasure->done()) return;
  mCompensation = mMeasure->curve();
  mCompensationStrands = strands;
  mMeasure.reset();
  mFrame3d->renderer()->setCompensation(mCompensation);
}

void DesktopWindow::measureCompensationNow() {
  PictureOptions picture{mFrameSize, mSamples, mOptions.primitive};
  picture.reducedBelowFull = true; // as the frame budget's levels are drawn
  mCompensation = measureCompensationAtRest(mContext, *mPrepared, mViewScene, picture, camera(), mMaxBindingBytes,
                                            2.0 * mBudget.targetMs());
  mCompensationStrands = static_cast<double>(mFrame3d->renderer()->strandCount());
}

bool DesktopWindow::takeBack(const std::exception& e) {
  const bool built = mGood.revision != UINT64_MAX;
  if (!built || mTookBack) return false;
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
    return false;
  }
  rebuildIfChanged();
  return true;
}

void DesktopWindow::followHead() {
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

} // namespace hs::app
