// The offscreen picture shows hair where the strands are: pixels at visible skeleton points are
// hair coloured, pixels far from any strand keep the background.
#include <gtest/gtest.h>

#include "Barriers.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "HairRenderer.h"
#include "Head.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

class HairRendererTest : public GpuTest {
protected:
  static constexpr std::uint32_t kWidth = 240, kHeight = 180;
  // Forms every one of `formations` in one submission, ready to draw.
  void form(std::initializer_list<const compute::WispFormation*> formations) {
    context().submitAndWait([&](VkCommandBuffer cmd) {
      for (const compute::WispFormation* f : formations) f->record(cmd, nullptr);
      engine::computeToRender(cmd);
    });
  }
  // The head seen from the front and a little above, kWidth x kHeight.
  static compute::Camera camera(const compute::Head& head) {
    return compute::orbitCamera(head.skull().center, 0.6f, 20.0f, 25.0f, static_cast<int>(kWidth),
                                static_cast<int>(kHeight));
  }
};

TEST_F(HairRendererTest, HairAppearsWhereTheStrandsProject) {
  const auto head = compute::makeProceduralHead();
  const auto patch = compute::ScalpPatch::fit(*head);
  const TestHair hair = makeTestHair(patch, {80, 80, 80, 80, 80, 80}, {10, 10, 10, 10, 10, 10}, 4u, true);
  compute::WispFormation formation(context(), hair.layout, patch);
  const std::uint32_t width = 320, height = 240;
  app::HairRenderer renderer(context(), head->mesh(), hair.layout, formation.buffers(), width, height);
  const compute::Camera camera = compute::orbitCamera(head->skull().center, 0.6f, 20.0f, 25.0f,
                                                      static_cast<int>(width), static_cast<int>(height));
  app::RenderStyle style;
  context().submitAndWait([&](VkCommandBuffer cmd) {
    formation.record(cmd, nullptr);
    engine::computeToRender(cmd);
    renderer.record(cmd, camera, style);
  });
  const std::vector<std::uint8_t> pixels = renderer.readPixels();
  ASSERT_EQ(pixels.size(), std::size_t{width} * height * 4);
  auto at = [&](glm::ivec2 p) {
    const std::size_t i = (static_cast<std::size_t>(p.y) * width + static_cast<std::size_t>(p.x)) * 4;
    return glm::vec3(pixels[i], pixels[i + 1], pixels[i + 2]) / 255.0f;
  };
  auto isHair = [](glm::vec3 c) { return (c.r + c.g + c.b) / 3.0f < 0.42f && c.r >= c.b; };

  std::size_t visible = 0, hairy = 0;
  for (const auto& w : hair.layout.wisps)
    for (std::uint32_t j = 2; j < w.controlPointCount; ++j) {
      const glm::vec3 p(hair.layout.controlPoints[w.firstControlPoint + j].position);
      const compute::Ray ray = camera.rayThroughPixel(camera.project(p));
      const auto hit = head->mesh().raycast(ray.origin, ray.direction);
      if (hit && hit->t < glm::length(p - ray.origin)) continue; // behind the head
      const glm::ivec2 px(camera.project(p));
      if (px.x < 0 || px.y < 0 || px.x >= static_cast<int>(width) || px.y >= static_cast<int>(height)) continue;
      ++visible;
      hairy += isHair(at(px)) ? 1 : 0;
    }
  ASSERT_GT(visible, 20u);
  EXPECT_GE(static_cast<double>(hairy) / static_cast<double>(visible), 0.8) << hairy << " of " << visible;

  // The corners show the background colour.
  const glm::vec3 corner = at({2, 2});
  EXPECT_NEAR(corner.r, style.background.r, 0.02f);
  EXPECT_NEAR(corner.b, style.background.b, 0.02f);
}

// Ribbons drawn a part at a time, each part in a submission of its own (the density calibration's
// reference over a window's frames), make the picture one record() makes, byte for byte.
TEST_F(HairRendererTest, RibbonsDrawnAPartAtATimeAreTheWholePicture) {
  const auto head = compute::makeProceduralHead();
  const auto patch = compute::ScalpPatch::fit(*head);
  const TestHair hair = makeTestHair(patch, {60, 40, 60, 30}, {12, 9, 12, 14}, 7u, true);
  compute::WispFormation formation(context(), hair.layout, patch);
  form({&formation});
  const std::uint32_t width = kWidth, height = kHeight;
  const compute::Camera camera = HairRendererTest::camera(*head);
  const app::RenderStyle style;
  for (const VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
    SCOPED_TRACE(samples);
    app::HairRenderer renderer(context(), head->mesh(), hair.layout, formation.buffers(), width, height, samples);
    ASSERT_EQ(renderer.wispCount(), 4u);
    EXPECT_EQ(renderer.wispRenderPoints(1), std::uint64_t{40} * hair.layout.strands[60].renderPointCount);
    context().submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, camera, style); });
    const auto whole = renderer.readPixels();
    for (const std::vector<std::size_t>& ends : {std::vector<std::size_t>{1, 3, 4}, {0, 4}, {2, 2, 4}}) {
      std::size_t first = 0;
      for (const std::size_t end : ends) {
        context().submitAndWait([&](VkCommandBuffer cmd) { renderer.recordWisps(cmd, camera, style, first, end); });
        first = end;
      }
      EXPECT_EQ(renderer.readPixels(), whole) << "parts ending at " << ends.front() << ", ...";
    }
    context().submitAndWait([&](VkCommandBuffer cmd) { renderer.recordWisps(cmd, camera, style, 0, 2); });
    EXPECT_NE(renderer.readPixels(), whole) << "half the wisps must show less";
    renderer.setLevel(0.5f);
    EXPECT_THROW(context().submitAndWait([&](VkCommandBuffer cmd) { renderer.recordWisps(cmd, camera, style, 0, 4); }),
                 std::logic_error);
  }
}

// The window draws a stroke being drawn over the kept picture of the hairstyle instead of drawing
// everything again: that picture must be the one a single pass over the hairstyle and the live
// hair gives, for the first live hair and for the next one drawn over the same background.
TEST_F(HairRendererTest, LiveHairOverTheKeptPictureIsTheWholePicture) {
  const auto head = compute::makeProceduralHead();
  const auto patch = compute::ScalpPatch::fit(*head);
  const TestHair hair = makeTestHair(patch, {60, 60, 60}, {12, 12, 12}, 7u, true);
  const TestHair liveA = makeTestHair(patch, {40}, {9}, 11u, true);
  const TestHair liveB = makeTestHair(patch, {40}, {14}, 12u, true);
  compute::WispFormation formation(context(), hair.layout, patch);
  compute::WispFormation formA(context(), liveA.layout, patch);
  compute::WispFormation formB(context(), liveB.layout, patch);
  form({&formation, &formA, &formB});
  const std::uint32_t width = kWidth, height = kHeight;
  const compute::Camera camera = HairRendererTest::camera(*head);
  const app::RenderStyle style;
  for (const VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
    SCOPED_TRACE(samples);
    app::HairRenderer whole(context(), head->mesh(), hair.layout, formation.buffers(), width, height, samples);
    app::HairRenderer kept(context(), head->mesh(), hair.layout, formation.buffers(), width, height, samples, true);
    auto wholePicture = [&](const TestHair& live, const compute::WispFormation& form) {
      whole.setLiveHair(&form.buffers(), &live.layout);
      context().submitAndWait([&](VkCommandBuffer cmd) { whole.record(cmd, camera, style); });
      return whole.readPixels();
    };
    EXPECT_FALSE(kept.hasBackground());
    kept.setLiveHair(&formA.buffers(), &liveA.layout);
    context().submitAndWait([&](VkCommandBuffer cmd) { kept.record(cmd, camera, style); });
    ASSERT_TRUE(kept.hasBackground());
    const auto pictureA = kept.readPixels();
    EXPECT_EQ(pictureA, wholePicture(liveA, formA));
    kept.setLiveHair(&formB.buffers(), &liveB.layout);
    context().submitAndWait([&](VkCommandBuffer cmd) { kept.recordLiveOver(cmd); });
    const auto pictureB = kept.readPixels();
    EXPECT_EQ(pictureB, wholePicture(liveB, formB));
    EXPECT_NE(pictureA, pictureB) << "the two live wisps must differ on screen";
    // No live hair: the kept picture alone, the hairstyle without any live wisp.
    kept.setLiveHair(nullptr, nullptr);
    context().submitAndWait([&](VkCommandBuffer cmd) { kept.recordLiveOver(cmd); });
    whole.setLiveHair(nullptr, nullptr);
    context().submitAndWait([&](VkCommandBuffer cmd) { whole.record(cmd, camera, style); });
    EXPECT_EQ(kept.readPixels(), whole.readPixels());
    // Told not to keep it (an animation's frames), the renderer draws the same picture, has no
    // background to draw over afterwards, and keeps one again once told to.
    kept.setLiveHair(&formA.buffers(), &liveA.layout);
    kept.setKeepBackground(false);
    context().submitAndWait([&](VkCommandBuffer cmd) { kept.record(cmd, camera, style); });
    EXPECT_FALSE(kept.hasBackground());
    EXPECT_EQ(kept.readPixels(), pictureA);
    EXPECT_THROW(context().submitAndWait([&](VkCommandBuffer cmd) { kept.recordLiveOver(cmd); }), std::logic_error);
    kept.setKeepBackground(true);
    context().submitAndWait([&](VkCommandBuffer cmd) { kept.record(cmd, camera, style); });
    EXPECT_TRUE(kept.hasBackground());
    EXPECT_THROW(whole.setKeepBackground(true), std::logic_error) << "made without a background to keep";
  }
}

} // namespace
} // namespace hs::test
