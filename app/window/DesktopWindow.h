// The sketching window's state and its parts: what one open window holds (the document, the
// prepared hairstyle and its frame, the live wisp, the tablet, the view) and the member functions
// that drive it, defined in three files by concern: DesktopWindow.cpp (life cycle, editing,
// rebuilding after an edit), DesktopWindowInput.cpp (mouse, tablet, scripts, strokes, picking) and
// DesktopWindowDraw.cpp (the frame's one submission, the panels, screenshots). Private to
// app/window: runDesktop (DesktopApp.cpp) is the public entry.
#pragma once

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "Context.h"
#include "DensityCalibration.h"
#include "DesktopApp.h"
#include "FrameBudget.h"
#include "FrameReport.h"
#include "InputScript.h"
#include "LiveWisp.h"
#include "RenderedFrame.h"
#include "OrbitView.h"
#include "Panels.h"
#include "Presenter.h"
#include "PreparedScene.h"
#include "SceneDocument.h"
#include "TabletThread.h"

namespace hs::app {

enum class Mode { Sketch, Physics, KeyFrames };

inline const char* modeName(Mode m) {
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
  float level = 1.0f; // the strand level of detail
  bool operator==(const PictureState&) const = default;
  // The same head and hairstyle seen the same way (the live wisp aside).
  bool sameBackground(const PictureState& o) const {
    return sameView(o) && revision == o.revision && level == o.level;
  }
  bool sameView(const PictureState& o) const {
    return eye == o.eye && target == o.target && fovYDegrees == o.fovYDegrees && size == o.size;
  }
};

class DesktopWindow {
public:
  DesktopWindow(const DesktopOptions& options, const DeviceOptions& device, GLFWwindow* window);

  ~DesktopWindow();

  int run();

  void onKey(int key, int mods);
  // The wheel zooms; with Shift it sets the mouse's pen pressure (no tablet), 5 % a step, and with
  // Ctrl its tilt, 5 degrees a step (also while a stroke is drawn: the samples after it lean so).
  void onScroll(double dy);

  // From GLFW's callbacks: nothing may be thrown through its C code.
  void safely(const InputEvent& e);

private:
  static engine::Context makeWindowContext(const DeviceOptions& device);
  static compute::Scene initialScene(const DesktopOptions& o);
  static std::filesystem::path recoveryOf(const DesktopOptions& o);

  compute::Camera camera() const;

  void openTablet();

  // The pen's reports since the last frame (read on the tablet's thread) become the same events as
  // the mouse's: its pressure sets closeness and its tilt fuzziness, exactly as in a scene file's
  // strokes.
  void pollTablet();

  // Recreates the swapchain when the window's framebuffer changed size (the picture follows in
  // rebuildIfChanged). False while it has no area.
  bool followWindowSize();

  void pollMouse();

  void playScript();

  void handle(const InputEvent& e);

  void addSample(const InputEvent& e);

  void finishStroke();

  // The wisp the next finished stroke becomes (its stroke aside); the live wisp under the pen is
  // formed from the same, so it looks exactly as the wisp will.
  compute::WispDesc newWisp() const;

  // While a stroke is drawn (not a force stroke), the hair it will become grows under the pen: the
  // stroke so far is captured on the host and its one wisp formed on the GPU (LiveWisp) each frame
  // new samples arrived. A stroke that does not (yet) start on the scalp shows as a line only.
  void updateLiveWisp();

  void showLiveWisp(const compute::CapturedWisp& captured);

  void hideLiveWisp();
  // The live wisp made for the next stroke, its passes run once (their pipelines built), in a frame
  // that draws nothing else: a stroke's first frames then only update it.
  void prepareLiveWisp();

  // The wisps strokes edit, as the prepared scene captured them (at rest), one for one with
  // editedWisps(): null when the picture is a key-frame timeline (its wisps are tracks).
  const std::vector<compute::CapturedWisp>* editedSkeletons() const;

  void pick(glm::vec2 pixel);

  void key(const std::string& k);

  void setMode(Mode m);

  void save(const std::string& path);

  void rebuildIfChanged();

  // The density compensation (DensityCalibration), measured for the hairstyle at rest from the
  // view: a picture in each frame that draws nothing else, the hairstyle at full density; measured
  // again once edits have changed its strand count by more than kRemeasuredChange (starting again
  // after each edit until then). Meanwhile pictures below full density draw the last one
  // measured, or, before any, the unmeasured pixel per strand.
  void measureCompensationStep(const compute::Camera& view, const RenderStyle& style);
  // An animation built before any hairstyle was measured: measures its hairstyle at rest at once.
  void measureCompensationNow();

  // What could not be built is taken back once, and said why: an edit the GPU cannot take (more
  // hair than a buffer holds, say) is undone, a mode that cannot show the hairstyle is left for the
  // one before. Anything else (the scene as it was opened, a window too large) is the caller's:
  // false, and the caller rethrows.
  bool takeBack(const std::exception& e);

  // Strokes are captured on the document's head: when another scene came in (a recovery opened,
  // say) with another head or scalp, the capture head follows and the live wisp is made anew.
  void followHead();

  // One submission: the frame's compute passes (the simulation or the key frames and the formation
  // when animating; the formation once after each edit; the live wisp), the render, the copy into
  // the swapchain image and the panels.
  void drawFrame();

  // The window's panels: mode, timings, the new and the selected wisp's style, physics and the
  // key-frame timeline, undo/redo and save. Every change goes through the document (undoable).
  void panels();

  void screenshot(const std::string& path);

  const DesktopOptions& mOptions;
  GLFWwindow* mWindow;
  std::uint64_t mMaxBindingBytes; // hair past it (or past the device's limit) is drawn in batches
  engine::Context mContext;
  engine::Presenter mPresenter;
  SceneDocument mDocument;
  std::unique_ptr<compute::Head> mHead; // what strokes are captured on before they become wisps
  compute::ScalpPatch mPatch;
  Panels mPanels;
  compute::Scene mViewScene; // what mPrepared was made from: the document's scene, or in sketch mode its edited key
  std::unique_ptr<compute::PreparedScene> mPrepared;
  std::unique_ptr<RenderedFrame> mFrame3d;
  std::vector<engine::PassTime> mTimes;
  std::vector<engine::PassTime> mFormationTimes; // of the last frame that formed the hairstyle at rest
  bool mPassPanelOpen = false; // the panel of GPU times per pass, as last drawn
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
  // The frame before drew a moving picture too: mFrameSeconds is then a frame's time, not a wait.
  bool mWasMoving = false;
  FrameBudget mBudget{30.0};                     // the level of detail that holds --fps ...
  bool mLodAuto = true;                          // ... when --lod is auto
  float mLevel = 1.0f;                           // the level the hairstyle is drawn at (or --lod N's)
  std::optional<std::uint64_t> mLodStrands;      // --lod N
  std::optional<CompensationCurve> mCompensation; // the last measured, drawn by every frame built since
  double mCompensationStrands = 0.0;              // the strands it was measured for: again past 10 % more or fewer
  static constexpr double kRemeasuredChange = 0.1;
  std::unique_ptr<CompensationMeasure> mMeasure;  // of mFrame3d's hairstyle at rest, under way
  std::string mPhase = "start";                  // the script's last mark
  FrameReport mReport;                           // --frame-report
  std::chrono::steady_clock::time_point mLastFrame = std::chrono::steady_clock::now();
  input::MousePen mMouse; // the mouse's pen pressure and tilt (the panel, Shift+ and Ctrl+wheel)
  struct MouseCursor {
    glm::vec2 position{0.0f};
    bool shown = false; // over the picture (not a panel) in sketch mode, without a tablet
    float pressure = 0.5f;
  } mMouseCursor;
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
    glm::vec2 tilt; // degrees (tiltX, tiltY)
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

} // namespace hs::app
