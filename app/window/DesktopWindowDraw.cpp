#include "DesktopWindow.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "HairRenderer.h"
#include "ParameterRanges.h"
#include "PngFile.h"
#include "StrokeCapture.h"

namespace hs::app {

namespace {

// The panel's sliders keep inside the scene's parameter ranges (the reader would refuse anything
// else when the scene is saved and opened again); where a range is open-ended, the slider shows a
// span of its own inside it.
constexpr compute::ParameterRange kPressure = compute::parameterRange("wisps[].stroke.samples[].pressure");
constexpr compute::ParameterRange kStrands = compute::parameterRange("wisps[].strands");
constexpr compute::ParameterRange kThickness = compute::parameterRange("wisps[].thicknessRoot");
constexpr compute::ParameterRange kCloseness = compute::parameterRange("style.pressureToCloseness.outputMax");
constexpr compute::ParameterRange kGamma = compute::parameterRange("style.pressureToCloseness.gamma");
constexpr compute::ParameterRange kFuzziness = compute::parameterRange("style.tiltToFuzziness.outputMax");
static_assert(kFuzziness.lo == compute::parameterRange("style.tiltToFuzziness.outputMin").lo &&
              kFuzziness.hi == compute::parameterRange("style.tiltToFuzziness.outputMin").hi);

float sliderMin(const compute::ParameterRange& r, float shown) {
  return r.hasLo() ? std::max(static_cast<float>(r.lo), shown) : shown;
}
float sliderMax(const compute::ParameterRange& r, float shown) {
  return r.hasHi() ? std::min(static_cast<float>(r.hi), shown) : shown;
}
int clampTo(const compute::ParameterRange& r, int v) {
  return std::clamp(v, static_cast<int>(r.lo), static_cast<int>(r.hi));
}

// A pen at `at`: a ring, filled the harder it presses while it touches, and a tick from its centre
// toward where the pen leans (tilt, degrees: tiltX to the right, tiltY down the screen), the longer
// the more it leans (none when upright).
void drawPenCursor(ImDrawList* draw, glm::vec2 at, float pressure, bool touching, glm::vec2 tilt) {
  const ImU32 ink = IM_COL32(20, 20, 20, 200);
  draw->AddCircle(ImVec2(at.x, at.y), 6.0f, ink, 16, 1.5f);
  if (touching) draw->AddCircleFilled(ImVec2(at.x, at.y), 2.0f + 4.0f * pressure, IM_COL32(90, 50, 20, 200));
  compute::StrokeSample lean;
  lean.tiltX = tilt.x;
  lean.tiltY = tilt.y;
  const float degrees = compute::StrokeCapture::tiltMagnitudeDegrees(lean);
  const glm::vec2 toward(std::tan(glm::radians(tilt.x)), std::tan(glm::radians(tilt.y)));
  if (!(degrees >= 0.5f) || !(glm::length(toward) > 0.0f)) return;
  const glm::vec2 tip = at + glm::normalize(toward) * (6.0f + 18.0f * std::sin(glm::radians(degrees)));
  draw->AddLine(ImVec2(at.x, at.y), ImVec2(tip.x, tip.y), ink, 2.0f);
}

double gpuTotal(const std::vector<engine::PassTime>& times) {
  double total = 0.0;
  for (const auto& t : times) total += t.milliseconds;
  return total;
}

} // namespace

void DesktopWindow::drawFrame() {
  const compute::Scene& scene = mDocument.scene();
  const bool animating = mFrame3d->frame().motion() != compute::Frame::Motion::Rest;
  const bool forming = !animating && !mFormed;
  const RenderedFrame::ExtraPasses live = [this](VkCommandBuffer cmd, engine::GpuTimer* timer) {
    if (mLiveShown) mLive->record(cmd, timer);
  };
  const compute::Camera view = camera();
  const RenderStyle style = styleOf(scene);
  // The frame budget's level, drawn at the level measured below it when the compensation was
  // measured (its widths hold the quality bound there).
  const float level = mLodAuto && mCompensation ? measuredLevelFor(*mCompensation, mLevel) : mLevel;
  // At rest, a picture that would come out the same is not drawn again: the frame only copies it
  // and draws the panels (an idle window, or one whose panels are being used, costs no render).
  // While a stroke is drawn, only its wisp is drawn, over the kept picture of the hairstyle.
  const PictureState state{view.eye, view.target, view.fovYDegrees, mFrameSize, mBuiltRevision, mLiveShown,
                           mLiveSamples, level};
  mFrame3d->setLevel(level);
  // A timestamp after every pass only while the pass panel is open or a frame report records them;
  // otherwise the frame's GPU time alone (the title bar's, the frame budget's).
  mFrame3d->setPassTimes(mPassPanelOpen || mOptions.frameReport);
  // An animation's pictures are each new, and one below full density (orbiting) is refined before
  // a stroke would be drawn over it: none of them is kept aside for strokes.
  mFrame3d->renderer()->setKeepBackground(!animating && level >= 1.0f);
  const bool sameHair = state.sameBackground(mPictureState) && !animating && !forming &&
                        mFrame3d->renderer()->hasBackground();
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
  const double panelsMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now).count();
  const HairRenderer& renderer = *mFrame3d->renderer();
  const engine::Presenter::Presented presented =
      mPresenter.present(frame, [&renderer] { return renderer.shownPicture(); }, &Panels::record);
  const double presentMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now).count() -
                           panelsMs;
  if (presented.resize) {
    int w = 0, h = 0;
    glfwGetFramebufferSize(mWindow, &w, &h);
    if (w > 0 && h > 0) mPresenter.resize({static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h)});
  }
  if (!presented.submitted) return; // the same frame again next time
  if (mOptions.frameReport) {
    FrameSample sample{mPhase, 1000.0 * mFrameSeconds, 0.0, {}, level, mFrame3d->renderer()->drawnStrands(), presentMs};
    sample.measuredCompensation = level < 1.0f && mFrame3d->renderer()->compensation().has_value();
    if (redrawn) {
      const std::vector<engine::PassTime> times = mFrame3d->passTimes();
      sample.gpuMs = gpuTotal(times);
      for (const engine::PassTime& t : times) sample.passMs.emplace_back(t.name, t.milliseconds);
    }
    mReport.add(std::move(sample));
  }
  if (!redrawn) {
    mWasMoving = false;
    // Nothing moves and nothing was drawn: the next frame refines the picture toward full density
    // (not while a stroke is drawn over the kept picture, which would draw it all again).
    if (mLodAuto && mLevel < 1.0f && !animating && !mStroke) mLevel = mBudget.next(mLevel, 0.0, false);
    // At full density with nothing to draw: a step of the density compensation's measurement.
    if (mLodAuto && mLevel >= 1.0f && !animating && !mStroke) measureCompensationStep(view, style);
    if (!animating && !mStroke && !mMeasure) prepareLiveWisp();
    return;
  }
  // A stroke drawn over the kept picture leaves the hairstyle's level as it was drawn.
  const bool moving = (animating && !mPaused) || !state.sameView(mPictureState);
  mPictureState = state;
  mTimes = mFrame3d->passTimes();
  if (forming) {
    mFormed = true;
    mFormationTimes = mTimes;
  }
  if (animating) {
    if (!mPaused) ++mPhysicsFrame;
    if (mFrame3d->frame().timeline() && mPhysicsFrame >= mFrame3d->frame().timeline()->frameCount()) mPhysicsFrame = 0;
  }
  const double total = gpuTotal(mTimes);
  // The budget holds the rate the window shows: it steers by the time from one frame to the next
  // (the GPU's work, the panels and the presentation), not the GPU's alone; the first frame that
  // moves after a still picture came after a wait, so it steers by the GPU's time.
  const double shownMs = mWasMoving ? std::max(total, 1000.0 * mFrameSeconds) : total;
  mWasMoving = moving;
  if (mLodAuto && (animating || forming || !sameHair)) mLevel = mBudget.next(mLevel, shownMs, moving);
  std::ostringstream title;
  title << "hairsketch - " << modeName(mMode) << " - " << scene.wisps.size() << " wisps - GPU " << std::fixed
        << std::setprecision(1) << total << " ms" << (mDocument.dirty() ? " - unsaved" : "");
  glfwSetWindowTitle(mWindow, title.str().c_str());
}

void DesktopWindow::panels() {
  const compute::Scene& scene = mDocument.scene();
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  // Where the pen is, touching or hovering (a libusb tablet does not move the pointer).
  if (mPen) drawPenCursor(draw, mPen->position, mPen->pressure, mPen->touching, mPen->tilt);
  // The mouse's pen beside the pointer: its pressure while it draws and its tilt (it has none of
  // its own: the panel's, Ctrl+wheel's).
  if (mMouseCursor.shown)
    drawPenCursor(draw, mMouseCursor.position, mMouseCursor.pressure, mStroke.has_value(), {mMouse.tilt(), 0.0f});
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
  if (const HairRenderer* renderer = mFrame3d ? mFrame3d->renderer() : nullptr)
    ImGui::Text("level of detail %.0f %% (%s): %llu strands drawn", 100.0 * renderer->level(),
                mLodAuto ? "auto" : "fixed", static_cast<unsigned long long>(renderer->drawnStrands()));
  mPassPanelOpen = ImGui::CollapsingHeader("GPU time per pass");
  if (mPassPanelOpen) {
    for (const auto& t : mTimes) ImGui::Text("%-18s %8.3f ms", t.name.c_str(), t.milliseconds);
    // The frame's own time until the next picture drawn records one per pass.
    if (mTimes.size() == 1 && mTimes.front().name == RenderedFrame::kFrameTime)
      ImGui::TextDisabled("each pass's time from the next picture drawn");
    if (mFormed && mFrame3d->frame().motion() == compute::Frame::Motion::Rest) {
      ImGui::TextDisabled("the hairstyle, when last formed:");
      for (const auto& t : mFormationTimes)
        if (t.name != "render" && t.name != "line strips") ImGui::TextDisabled("%-18s %8.3f ms", t.name.c_str(), t.milliseconds);
    }
  }
  if (ImGui::CollapsingHeader("Sketch", ImGuiTreeNodeFlags_DefaultOpen)) {
    float mousePressure = mMouse.pressure();
    if (ImGui::SliderFloat("mouse pressure", &mousePressure, static_cast<float>(kPressure.lo),
                           static_cast<float>(kPressure.hi)))
      mMouse.setPressure(mousePressure);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Shift+wheel; Shift presses 0.9, Alt 0.2");
    float mouseTilt = mMouse.tilt();
    if (ImGui::SliderFloat("mouse tilt (deg)", &mouseTilt, 0.0f, input::MousePen::maxTiltDegrees(), "%.0f"))
      mMouse.setTilt(mouseTilt);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Ctrl+wheel, 5 degrees a step, also while drawing: a tilted pen draws fuzzier hair");
    ImGui::InputInt("strands (new wisps)", &mNewStrands);
    mNewStrands = clampTo(kStrands, mNewStrands);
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
      mEdited.strandCount = static_cast<std::uint32_t>(clampTo(kStrands, strands));
      commit |= ImGui::IsItemDeactivatedAfterEdit();
      float mm[2] = {1000.0f * mEdited.thicknessRoot, 1000.0f * mEdited.thicknessTip};
      ImGui::SliderFloat2("width root/tip (mm)", mm, 1000.0f * sliderMin(kThickness, 0.00005f),
                          1000.0f * sliderMax(kThickness, 0.005f));
      mEdited.thicknessRoot = mm[0] / 1000.0f;
      mEdited.thicknessTip = mm[1] / 1000.0f;
      commit |= ImGui::IsItemDeactivatedAfterEdit();
      // A wisp without a stroke (imported, or given as control points) has its closeness and
      // fuzziness in its points: its curves would change nothing.
      if (!mEdited.stroke) ImGui::TextDisabled("its closeness and fuzziness are its control points'");
      ImGui::BeginDisabled(!mEdited.stroke);
      compute::StyleCurve& closeness = mEdited.style->pressureToCloseness;
      float spread[2] = {1000.0f * closeness.outputMin, 1000.0f * closeness.outputMax};
      ImGui::SliderFloat2("pressure -> closeness (x1000)", spread, 1000.0f * sliderMin(kCloseness, 0.0f),
                          1000.0f * sliderMax(kCloseness, 0.005f));
      closeness.outputMin = spread[0] / 1000.0f;
      closeness.outputMax = std::max(spread[1], spread[0]) / 1000.0f;
      commit |= ImGui::IsItemDeactivatedAfterEdit();
      ImGui::SliderFloat("closeness gamma", &closeness.gamma, sliderMin(kGamma, 0.2f), sliderMax(kGamma, 5.0f));
      commit |= ImGui::IsItemDeactivatedAfterEdit();
      // The fuzziness of the pen held upright (and of the mouse at tilt 0) and at full tilt: the
      // wisp's own tilt -> fuzziness output range, its stroke captured again.
      compute::StyleCurve& fuzz = mEdited.style->tiltToFuzziness;
      float fuzziness[2] = {fuzz.outputMin, fuzz.outputMax};
      ImGui::SliderFloat2("tilt -> fuzziness (min/max)", fuzziness, sliderMin(kFuzziness, 0.0f),
                          sliderMax(kFuzziness, 1.0f));
      fuzz.outputMin = fuzziness[0];
      fuzz.outputMax = std::max(fuzziness[1], fuzziness[0]);
      commit |= ImGui::IsItemDeactivatedAfterEdit();
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("min: the pen upright (tilt %.0f deg or less), max: tilted %.0f deg or more", fuzz.inputMin,
                          fuzz.inputMax);
      ImGui::EndDisabled();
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
    if (const compute::KeyFrameTimeline* timeline = mFrame3d ? mFrame3d->frame().timeline() : nullptr) {
      int frame = static_cast<int>(mPhysicsFrame);
      if (ImGui::SliderInt("frame", &frame, 0, static_cast<int>(timeline->frameCount()) - 1))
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

void DesktopWindow::screenshot(const std::string& path) {
  const HairRenderer& r = *mFrame3d->renderer();
  writePng(path, r.readPixels(), r.width(), r.height());
  std::cout << "screenshot: " << path << "\n";
}

} // namespace hs::app
