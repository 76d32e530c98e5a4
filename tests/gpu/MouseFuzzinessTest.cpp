// Fuzziness drawn with a mouse and edited afterwards, on the GPU formation. A mouse stroke (events
// as the window's mouse gives them, their samples what the window adds: strokeSample) drawn with a
// mouse tilt frays the wisp growing under the pen (LiveWisp): its render points spread around
// their fuzz-free positions (the same wisp formed with fuzziness 0), more the more it leans, and
// not at all upright. The selected wisp's fuzziness edit (its own tilt -> fuzziness output range,
// through the document as the panel makes it) changes the formed hair of a wisp drawn upright,
// survives a save and load, and undo gives the hair back as it was.
#include <cstring>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "DemoScene.h"
#include "GpuTest.h"
#include "HeadDistanceField.h"
#include "InputScript.h"
#include "LiveWisp.h"
#include "MousePen.h"
#include "PreparedScene.h"
#include "SceneDocument.h"
#include "SceneFile.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

namespace fs = std::filesystem;

// How far `points` lie from `fuzzFree`, point for point over `layout`'s strands (scene units).
struct Spread {
  double mean = 0.0;
  float largest = 0.0f;
};

Spread spreadOf(const compute::HairLayout& layout, const std::vector<glm::vec4>& points,
                const std::vector<glm::vec4>& fuzzFree) {
  Spread s;
  std::size_t n = 0;
  for (const gpu::StrandGpu& strand : layout.strands)
    for (std::uint32_t i = 0; i < strand.renderPointCount; ++i) {
      const std::size_t p = strand.firstRenderPoint + i;
      const float d = glm::length(glm::vec3(points.at(p)) - glm::vec3(fuzzFree.at(p)));
      s.mean += d;
      s.largest = std::max(s.largest, d);
      ++n;
    }
  if (n > 0) s.mean /= static_cast<double>(n);
  return s;
}

compute::CapturedWisp withoutFuzziness(compute::CapturedWisp wisp) {
  for (compute::CapturedPoint& p : wisp.points) p.fuzziness = 0.0f;
  return wisp;
}

class MouseFuzzinessTest : public GpuTest {
protected:
  MouseFuzzinessTest()
      : mScene(compute::makeDemoScene()), mHead(compute::loadHead(mScene.head)),
        mPatch(compute::ScalpPatch::fit(*mHead, mScene.head.scalp)),
        mField(*mHead, static_cast<int>(mScene.physics.distanceResolution)) {}

  // The demo's first stroke drawn again with the mouse: down, moves and up at its pixels, with the
  // mouse's pressure and no tilt of their own, each adding the sample the window adds.
  compute::Stroke mouseStroke(const app::input::MousePen& mouse) const {
    const compute::Stroke& drawn = *mScene.wisps.at(0).stroke;
    compute::Stroke stroke{drawn.camera, {}};
    for (std::size_t i = 0; i < drawn.samples.size(); ++i) {
      app::InputEvent e;
      e.kind = i == 0 ? app::InputEvent::Kind::Down
               : i + 1 == drawn.samples.size() ? app::InputEvent::Kind::Up
                                               : app::InputEvent::Kind::Move;
      e.position = drawn.samples[i].screen;
      e.pressure = mouse.pressure();
      stroke.samples.push_back(app::strokeSample(e, mouse, 0.01 * static_cast<double>(i)));
    }
    return stroke;
  }

  compute::CapturedWisp capture(const compute::Stroke& stroke) const {
    return compute::StrokeCapture(*mHead, mPatch, mScene.style, mScene.capture).capture(stroke);
  }

  compute::WispStyle style() const {
    compute::WispStyle s;
    s.strandCount = 60;
    s.seed = 4242;
    return s;
  }

  float margin() const { return 0.005f * mHead->skull().radius; } // RenderedFrame::renderCollisionMargin

  // The live wisp's render points for `wisp`, and for the same wisp formed with fuzziness 0.
  Spread liveSpread(const compute::CapturedWisp& wisp) {
    app::LiveWisp live(context(), mPatch, mField, margin(), compute::formationSettings(mScene), wisp, style());
    context().submitAndWait([&](VkCommandBuffer cmd) { live.record(cmd, nullptr); });
    const std::vector<glm::vec4> drawn = live.buffers().readRenderPoints(context());
    const compute::HairLayout layout = live.layout();
    live.update(withoutFuzziness(wisp), style());
    context().submitAndWait([&](VkCommandBuffer cmd) { live.record(cmd, nullptr); });
    EXPECT_EQ(live.layout().renderPointCount, layout.renderPointCount);
    return spreadOf(layout, drawn, live.buffers().readRenderPoints(context()));
  }

  // A scene of the demo's head with `wisps` alone, formed on the GPU as any hairstyle is.
  std::vector<glm::vec4> formed(const compute::Scene& scene, compute::HairLayout* layout = nullptr) {
    const compute::PreparedScene prepared = compute::prepareScene(scene, "document");
    compute::WispFormation formation(context(), prepared.layout, prepared.patch);
    formation.run();
    if (layout) *layout = prepared.layout;
    return formation.buffers().readRenderPoints(context());
  }

  compute::Scene mScene;
  std::unique_ptr<compute::Head> mHead;
  compute::ScalpPatch mPatch;
  compute::HeadDistanceField mField;
};

TEST_F(MouseFuzzinessTest, ATiltedMouseStrokeIsFuzzier) {
  app::input::MousePen mouse;
  ASSERT_EQ(mouse.tilt(), 0.0f);
  const compute::CapturedWisp upright = capture(mouseStroke(mouse));
  for (const compute::CapturedPoint& p : upright.points) ASSERT_EQ(p.fuzziness, 0.0f);
  const Spread none = liveSpread(upright);
  EXPECT_EQ(none.largest, 0.0f) << "a mouse stroke at tilt 0 has no fuzz";

  mouse.wheelTilt(6); // Ctrl+wheel, 6 notches of 5 degrees
  ASSERT_EQ(mouse.tilt(), 30.0f);
  const compute::Stroke stroke = mouseStroke(mouse);
  for (const compute::StrokeSample& s : stroke.samples) ASSERT_EQ(s.tiltX, 30.0f) << "every sample carries the tilt";
  const compute::CapturedWisp tilted = capture(stroke);
  const float expected = mScene.style.tiltToFuzziness(30.0f);
  ASSERT_GT(expected, 0.3f);
  for (std::size_t j = 0; j < tilted.points.size(); ++j)
    EXPECT_NEAR(tilted.points[j].fuzziness, expected, 1e-4f) << "control point " << j;
  const Spread some = liveSpread(tilted);
  const float radius = mScene.fuzzinessRadius * expected; // the perturbation spheres' radius
  std::cout << "spread at 30 degrees: mean " << some.mean << ", largest " << some.largest << " (sphere radius "
            << radius << ")\n";
  EXPECT_GT(some.mean, 0.05 * radius) << "the strands fray around their fuzz-free places";

  mouse.wheelTilt(6); // 60 degrees: the default curve's full fuzziness
  const Spread more = liveSpread(capture(mouseStroke(mouse)));
  EXPECT_GT(more.mean, 1.5 * some.mean) << "more tilt, fuzzier";
}

TEST_F(MouseFuzzinessTest, TheSelectedWispsFuzzinessEditChangesTheHair) {
  const fs::path dir = fs::temp_directory_path() /
                       ("hs-mouse-fuzz-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  compute::Scene scene = mScene;
  scene.wisps.clear();
  scene.keyFrames = {};
  compute::WispDesc wisp;
  wisp.stroke = mouseStroke(app::input::MousePen{}); // upright: fuzziness 0 everywhere
  wisp.strandCount = 60;
  wisp.seed = 4242;
  scene.wisps.push_back(wisp);
  app::SceneDocument doc(scene, std::nullopt, dir / "recovery.json");
  compute::HairLayout layout;
  const std::vector<glm::vec4> before = formed(doc.scene(), &layout);

  // What the panel does: the wisp's own curves (the scene's until it has some), edited.
  const auto edit = [&](float outputMin, float outputMax) {
    compute::WispDesc edited = doc.editedWisps().at(0);
    if (!edited.style) edited.style = doc.scene().style;
    edited.style->tiltToFuzziness.outputMin = outputMin;
    edited.style->tiltToFuzziness.outputMax = outputMax;
    doc.replaceWisp(0, edited, "change wisp style");
  };
  // The curve's top alone changes nothing of a wisp drawn upright (every tilt below its start) ...
  edit(0.0f, 0.3f);
  EXPECT_EQ(spreadOf(layout, formed(doc.scene()), before).largest, 0.0f);
  // ... its bottom, the untilted pen's fuzziness, frays it.
  edit(0.6f, 1.0f);
  const compute::PreparedScene prepared = compute::prepareScene(doc.scene(), "document");
  for (const compute::CapturedPoint& p : prepared.wisps.at(0).points) ASSERT_FLOAT_EQ(p.fuzziness, 0.6f);
  const std::vector<glm::vec4> after = formed(doc.scene());
  const Spread fuzz = spreadOf(layout, after, before);
  std::cout << "spread after the edit: mean " << fuzz.mean << ", largest " << fuzz.largest << "\n";
  EXPECT_GT(fuzz.mean, 0.05 * 0.6 * mScene.fuzzinessRadius);

  // Saved and opened again, the edit is the same hair, bit for bit.
  doc.save(dir / "edited.json");
  const std::vector<glm::vec4> reloaded = formed(compute::loadScene(dir / "edited.json"));
  ASSERT_EQ(reloaded.size(), after.size());
  EXPECT_EQ(std::memcmp(reloaded.data(), after.data(), after.size() * sizeof(glm::vec4)), 0);
  // Undone (both edits), the hair is as it was drawn.
  ASSERT_TRUE(doc.undo());
  ASSERT_TRUE(doc.undo());
  EXPECT_FALSE(doc.editedWisps().at(0).style);
  EXPECT_EQ(spreadOf(layout, formed(doc.scene()), before).largest, 0.0f);
  fs::remove_all(dir);
}

} // namespace
} // namespace hs::test
