// The strand primitives against each other and against what a strand must look like: every
// primitive's picture of the same hair within the quality bound of the ribbons' (the hair's
// coverage within 5 %), the compute rasterizer covering exactly the pixels a CPU walk of a known
// segment gives, and the head hiding a strand behind it in every primitive.
#include <cmath>

#include <gtest/gtest.h>

#include "Barriers.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "HairRenderer.h"
#include "Head.h"
#include "PictureQuality.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

// A hairstyle of one strand of two render points, placed by hand.
struct OneSegment {
  OneSegment(const engine::Context& context, const compute::ScalpPatch& patch, glm::vec4 a, glm::vec4 b)
      : layout(oneStrand()), buffers(context, layout, patch, {}) {
    const glm::vec4 points[] = {a, b};
    engine::uploadBuffer(context, buffers.renderPoints, points, sizeof(points));
  }
  static compute::HairLayout oneStrand() {
    compute::HairLayout l;
    gpu::StrandGpu strand{};
    strand.firstRenderPoint = 0;
    strand.renderPointCount = 2;
    l.strands.push_back(strand);
    gpu::WispGpu wisp{};
    wisp.firstStrand = 0;
    wisp.strandCount = 1;
    l.wisps.push_back(wisp);
    l.renderPointCount = 2;
    return l;
  }
  compute::HairLayout layout;
  compute::HairBuffers buffers;
};

// Six plain wisps of 120 strands, formed.
struct SixWisps {
  SixWisps(engine::Context& context, const compute::ScalpPatch& patch)
      : hair(makeTestHair(patch, {120, 120, 120, 120, 120, 120}, {10, 10, 10, 10, 10, 10}, 4u, true)),
        formation(context, hair.layout, patch) {
    context.submitAndWait([&](VkCommandBuffer cmd) {
      formation.record(cmd, nullptr);
      engine::computeToRender(cmd);
    });
  }
  TestHair hair;
  compute::WispFormation formation;
};

class StrandPrimitiveTest : public GpuTest {
protected:
  static constexpr std::uint32_t kWidth = 320, kHeight = 240;

  void SetUp() override {
    GpuTest::SetUp();
    mHead = compute::makeProceduralHead();
    mPatch.emplace(compute::ScalpPatch::fit(*mHead));
    mCamera = compute::orbitCamera(mHead->skull().center, 0.6f, 20.0f, 25.0f, static_cast<int>(kWidth),
                                   static_cast<int>(kHeight));
  }

  std::vector<std::uint8_t> draw(const compute::HairLayout& layout, const compute::HairBuffers* buffers,
                                 app::StrandPrimitive primitive, const compute::Camera& camera, float level = 1.0f,
                                 std::uint64_t* drawn = nullptr) {
    const app::HairSource source{&layout, buffers, 0};
    app::HairRenderer renderer(context(), mHead->mesh(),
                               buffers ? std::span<const app::HairSource>(&source, 1) : std::span<const app::HairSource>(),
                               kWidth, kHeight, VK_SAMPLE_COUNT_1_BIT, false, primitive);
    renderer.setLevel(level);
    if (drawn) *drawn = renderer.drawnStrands();
    context().submitAndWait([&](VkCommandBuffer cmd) { renderer.record(cmd, camera, app::RenderStyle{}); });
    return renderer.readPixels();
  }

  std::unique_ptr<compute::Head> mHead;
  std::optional<compute::ScalpPatch> mPatch;
  compute::Camera mCamera;
};

TEST_F(StrandPrimitiveTest, EveryPrimitiveHoldsTheQualityBound) {
  const SixWisps six(context(), *mPatch);
  const TestHair& hair = six.hair;
  const compute::WispFormation& formation = six.formation;
  const auto bare = draw(hair.layout, nullptr, app::StrandPrimitive::Ribbon, mCamera);
  const auto ribbons = draw(hair.layout, &formation.buffers(), app::StrandPrimitive::Ribbon, mCamera);
  for (app::StrandPrimitive primitive : app::kStrandPrimitives) {
    SCOPED_TRACE(std::string(app::primitiveName(primitive)));
    const app::PictureQuality q =
        app::comparePictures(bare, ribbons, draw(hair.layout, &formation.buffers(), primitive, mCamera));
    ASSERT_GT(q.referenceCoverage, 0.01) << "the hair must be on screen";
    EXPECT_LE(std::abs(q.coverageError()), 0.05) << "coverage " << q.coverage << " against " << q.referenceCoverage;
    EXPECT_LE(q.meanColorDifference, 0.15);
    if (primitive == app::StrandPrimitive::Ribbon) {
      EXPECT_EQ(q.meanColorDifference, 0.0);
    }
  }
}

// Half the strands, drawn wider (the density compensation), cover what the whole hairstyle
// covers, within the quality bound, with ribbons and with lines.
TEST_F(StrandPrimitiveTest, HalfTheStrandsCoverWhatTheWholeHairstyleCovers) {
  const SixWisps six(context(), *mPatch);
  const TestHair& hair = six.hair;
  const compute::WispFormation& formation = six.formation;
  const auto bare = draw(hair.layout, nullptr, app::StrandPrimitive::Ribbon, mCamera);
  const auto ribbons = draw(hair.layout, &formation.buffers(), app::StrandPrimitive::Ribbon, mCamera);
  for (app::StrandPrimitive primitive : {app::StrandPrimitive::Ribbon, app::StrandPrimitive::Line}) {
    SCOPED_TRACE(std::string(app::primitiveName(primitive)));
    std::uint64_t drawn = 0;
    const auto half = draw(hair.layout, &formation.buffers(), primitive, mCamera, 0.5f, &drawn);
    EXPECT_EQ(drawn, 6u * 60u); // every wisp's first half
    const app::PictureQuality q = app::comparePictures(bare, ribbons, half);
    EXPECT_LE(std::abs(q.coverageError()), 0.05) << "coverage " << q.coverage << " against " << q.referenceCoverage;
    EXPECT_LE(q.meanColorDifference, 0.2);
    EXPECT_NE(half, draw(hair.layout, &formation.buffers(), primitive, mCamera)) << "fewer strands must show";
  }
}

// Lines just below full density are drawn no narrower than at full density (where the device draws
// wide lines): a few strands fewer cover about what every strand covers, not a line's narrowing less.
TEST_F(StrandPrimitiveTest, LinesJustBelowFullDensityCoverWhatFullDensityCovers) {
  if (!context().wideLines()) GTEST_SKIP() << "the device draws no wide lines";
  const SixWisps six(context(), *mPatch);
  const TestHair& hair = six.hair;
  const compute::WispFormation& formation = six.formation;
  const auto bare = draw(hair.layout, nullptr, app::StrandPrimitive::Ribbon, mCamera);
  const auto full = draw(hair.layout, &formation.buffers(), app::StrandPrimitive::Line, mCamera);
  std::uint64_t drawn = 0;
  const auto most = draw(hair.layout, &formation.buffers(), app::StrandPrimitive::Line, mCamera, 0.95f, &drawn);
  EXPECT_EQ(drawn, 6u * 114u);
  const app::PictureQuality q = app::comparePictures(bare, full, most);
  // -0.4 % drawn so; -1.5 % with the lines a pixel wide below full density.
  EXPECT_LE(std::abs(q.coverageError()), 0.01) << "coverage " << q.coverage << " against " << q.referenceCoverage;
}

// One straight strand in front of the head, seen side on: the CPU walk of strand_raster.comp's rule
// (pixel centres along the major axis, the two pixels across nearest the line sharing it) gives the
// pixels it must cover; the picture is hair there and nowhere else.
TEST_F(StrandPrimitiveTest, ComputeStrandsCoverTheWalkOfAKnownSegment) {
  const glm::vec3 eye = mCamera.eye, forward = glm::normalize(mCamera.target - mCamera.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 up = glm::cross(right, forward);
  const glm::vec3 mid = eye + 0.25f * forward; // nearer the eye than the head
  const glm::vec4 points[] = {glm::vec4(mid - 0.05f * right + 0.011f * up, 0.0008f),
                              glm::vec4(mid + 0.05f * right - 0.013f * up, 0.0008f)};
  OneSegment segment(context(), *mPatch, points[0], points[1]);
  const compute::HairLayout& layout = segment.layout;
  const compute::HairBuffers& buffers = segment.buffers;

  const auto bare = draw(layout, nullptr, app::StrandPrimitive::Ribbon, mCamera);
  const auto picture = draw(layout, &buffers, app::StrandPrimitive::Compute, mCamera);
  const auto hairAt = [&](int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4;
    for (int c = 0; c < 3; ++c)
      if (std::abs(int{picture[i + c]} - int{bare[i + c]}) > app::kHairPixelThreshold) return true;
    return false;
  };

  // The walk: x is the major axis here.
  glm::vec2 a = mCamera.project(glm::vec3(points[0])), b = mCamera.project(glm::vec3(points[1]));
  ASSERT_GT(std::abs(b.x - a.x), 4.0f * std::abs(b.y - a.y));
  if (b.x < a.x) std::swap(a, b);
  std::vector<std::uint8_t> expected(std::size_t{kWidth} * kHeight, 0);
  std::size_t strong = 0;
  for (int k = static_cast<int>(std::ceil(a.x - 0.5f)); k < static_cast<int>(std::ceil(b.x - 0.5f)); ++k) {
    const float t = (static_cast<float>(k) + 0.5f - a.x) / (b.x - a.x);
    const float across = a.y + t * (b.y - a.y) - 0.5f;
    const int below = static_cast<int>(std::floor(across));
    float f = across - static_cast<float>(below);
    f = f < 0.2f ? 0.0f : (f > 0.8f ? 1.0f : f);
    for (const auto& [row, share] : {std::pair{below, 1.0f - f}, std::pair{below + 1, f}}) {
      if (share <= 0.0f) continue;
      expected[static_cast<std::size_t>(row) * kWidth + static_cast<std::size_t>(k)] = 1;
      // A share of a third or more of the strand's coverage shows.
      if (share > 0.34f) {
        ++strong;
        EXPECT_TRUE(hairAt(k, row)) << "pixel " << k << "," << row << " share " << share;
      }
    }
  }
  ASSERT_GT(strong, 50u);
  for (int y = 0; y < static_cast<int>(kHeight); ++y)
    for (int x = 0; x < static_cast<int>(kWidth); ++x)
      if (hairAt(x, y)) {
        EXPECT_TRUE(expected[static_cast<std::size_t>(y) * kWidth + x]) << "pixel " << x << "," << y;
      }
}

// A strand behind the head does not show through it, whatever draws it: the picture is the bare
// head's, pixel for pixel.
TEST_F(StrandPrimitiveTest, TheHeadHidesASegmentBehindIt) {
  const glm::vec3 forward = glm::normalize(mCamera.target - mCamera.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 behind = mCamera.target + 0.3f * forward; // the head is between it and the eye
  OneSegment segment(context(), *mPatch, glm::vec4(behind - 0.02f * right, 0.0002f),
                     glm::vec4(behind + 0.02f * right, 0.0002f));
  const auto bare = draw(segment.layout, nullptr, app::StrandPrimitive::Ribbon, mCamera);
  // In front of the head, the same segment shows (so the test could fail).
  const glm::vec3 front = mCamera.eye + 0.25f * forward;
  OneSegment visible(context(), *mPatch, glm::vec4(front - 0.02f * right, 0.0002f),
                     glm::vec4(front + 0.02f * right, 0.0002f));
  for (app::StrandPrimitive primitive : app::kStrandPrimitives) {
    SCOPED_TRACE(std::string(app::primitiveName(primitive)));
    EXPECT_EQ(draw(segment.layout, &segment.buffers, primitive, mCamera), bare);
    EXPECT_NE(draw(visible.layout, &visible.buffers, primitive, mCamera), bare);
  }
}

} // namespace
} // namespace hs::test
