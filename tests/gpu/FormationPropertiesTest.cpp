// The paper's properties of formed wisps (§3.5, Figs. 2, 4, 5), checked on the GPU output of the
// whole formation: skeletons pass through their control points, offsets are kept or fanned out by
// closeness, roots follow Eq. 4 on the head, fuzziness stays inside its spheres, reruns are
// bit-identical.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "Buffer.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "Head.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

struct Formed {
  std::vector<gpu::StrandRootGpu> roots;
  std::vector<glm::vec4> strandPoints;
  std::vector<glm::vec4> renderPoints;
};

Formed form(engine::Context& context, const compute::HairLayout& layout, const compute::ScalpPatch& patch) {
  compute::WispFormation formation(context, layout, patch);
  formation.run();
  return {engine::readBufferAs<gpu::StrandRootGpu>(context, formation.buffers().roots),
          engine::readBufferAs<glm::vec4>(context, formation.buffers().strandPoints),
          formation.buffers().readRenderPoints(context)};
}

class FormationProperties : public GpuTest {};

// A level of detail forms only the strands it draws, each exactly as the whole formation does:
// their render points bit for bit, every other strand's left as the buffer held them.
TEST_F(FormationProperties, ALevelFormsItsStrandsAsTheWholeFormationDoes) {
  const auto patch = capPatch();
  const TestHair hair = makeTestHair(patch, {40, 17, 1}, {12, 20, 6}, 5u);
  const Formed whole = form(context(), hair.layout, patch);
  compute::WispFormation formation(context(), hair.layout, patch);
  ASSERT_TRUE(formation.fused());
  // A mark in every render point first (the formation lends its buffers only as const).
  const std::vector<glm::vec4> cleared(formation.buffers().renderPointCount + 1, glm::vec4(-7.0f));
  engine::uploadBuffer(context(), const_cast<engine::Buffer&>(formation.buffers().renderPoints), cleared.data(),
                       cleared.size() * sizeof(glm::vec4));
  formation.setLevel(0.3f);
  formation.run();
  const std::vector<glm::vec4> part = formation.buffers().readRenderPoints(context());
  const compute::StrandLevels& levels = formation.buffers().levels;
  std::size_t formed = 0;
  for (std::uint32_t s = 0; s < hair.layout.strandCount(); ++s) {
    const gpu::StrandGpu& strand = hair.layout.strands[s];
    const bool drawn = levels.key[s] < 0.3f;
    formed += drawn;
    for (std::uint32_t i = 0; i < strand.renderPointCount; ++i) {
      const std::size_t p = strand.firstRenderPoint + i;
      if (drawn)
        ASSERT_EQ(std::memcmp(&part[p], &whole.renderPoints[p], sizeof(glm::vec4)), 0) << "strand " << s;
      else
        ASSERT_EQ(part[p], glm::vec4(-7.0f)) << "strand " << s << " was formed";
    }
  }
  EXPECT_EQ(formed, levels.drawnAt(0.3f));
  EXPECT_GT(formed, 3u);
  EXPECT_LT(formed, hair.layout.strandCount() / 2);
}

TEST_F(FormationProperties, SkeletonPassesThroughItsControlPoints) {
  const auto patch = capPatch();
  const TestHair hair = makeTestHair(patch, {5, 9}, {6, 11}, 3u);
  const Formed f = form(context(), hair.layout, patch);
  for (const auto& w : hair.layout.wisps) {
    const gpu::StrandGpu& skeleton = hair.layout.strands[w.firstStrand];
    ASSERT_EQ(skeleton.imitatorIndex, 0u);
    for (std::uint32_t j = 0; j < w.controlPointCount; ++j) {
      const glm::vec3 expected(hair.layout.controlPoints[w.firstControlPoint + j].position);
      const glm::vec3 rendered(f.renderPoints[skeleton.firstRenderPoint + j * w.samplesPerSegment]);
      // The root is the patch point at rootUV, evaluated on the GPU.
      EXPECT_LT(glm::length(rendered - expected), j == 0 ? 1e-5f : 1e-7f) << "control point " << j;
    }
  }
}

TEST_F(FormationProperties, ConstantClosenessKeepsEveryOffsetDistance) {
  const auto patch = capPatch();
  const TestHair hair = makeTestHair(patch, {40, 17}, {12, 20}, 5u, /*plain=*/true);
  const Formed f = form(context(), hair.layout, patch);
  for (const auto& s : hair.layout.strands) {
    const auto& w = hair.layout.wisps[s.wisp];
    const auto& skeleton = hair.layout.strands[w.firstStrand];
    const float offset = glm::length(glm::vec3(f.strandPoints[s.firstPoint]) - glm::vec3(f.strandPoints[skeleton.firstPoint]));
    for (std::uint32_t j = 1; j < s.pointCount; ++j) {
      const float d = glm::length(glm::vec3(f.strandPoints[s.firstPoint + j]) -
                                  glm::vec3(f.strandPoints[skeleton.firstPoint + j]));
      EXPECT_NEAR(d, offset, 1e-6f + 1e-4f * offset) << "strand " << s.imitatorIndex << " point " << j;
    }
  }
}

TEST_F(FormationProperties, RisingClosenessFansTheWispOut) {
  const auto patch = capPatch();
  TestHair hair = makeTestHair(patch, {60}, {10}, 9u, /*plain=*/true);
  for (std::uint32_t j = 0; j < 10; ++j) hair.layout.controlPoints[j].closeness = 0.0005f * (1.0f + 0.3f * static_cast<float>(j));
  const Formed f = form(context(), hair.layout, patch);
  auto meanSpread = [&](std::uint32_t j) {
    double sum = 0.0;
    for (std::uint32_t k = 1; k < 60; ++k)
      sum += glm::length(glm::vec3(f.strandPoints[k * 10 + j]) - glm::vec3(f.strandPoints[j]));
    return sum / 59.0;
  };
  const double ratio = meanSpread(9) / meanSpread(0);
  // Closeness rises 3.7x from root to tip; the spread follows it.
  EXPECT_NEAR(ratio, 3.7, 0.01);
  for (std::uint32_t j = 1; j < 10; ++j) EXPECT_GT(meanSpread(j), meanSpread(j - 1));
}

TEST_F(FormationProperties, RootsFollowTheArchimedesSpiral) {
  const auto patch = capPatch();
  const TestHair hair = makeTestHair(patch, {25}, {4}, 13u);
  const Formed f = form(context(), hair.layout, patch);
  const auto& w = hair.layout.wisps[0];
  const float c = hair.layout.controlPoints[0].closeness;
  std::vector<glm::vec3> seen;
  for (std::uint32_t k = 0; k < w.strandCount; ++k) {
    const float theta = static_cast<float>(k) * 3.14159265f / 6.0f; // 30 degrees per strand (Fig. 4)
    const glm::vec2 uv = w.rootUV + glm::vec2(c * theta * std::cos(theta), c * theta * std::sin(theta)); // Eq. 4
    EXPECT_NEAR(f.roots[k].uv.x, uv.x, 1e-6f) << "strand " << k;
    EXPECT_NEAR(f.roots[k].uv.y, uv.y, 1e-6f) << "strand " << k;
    EXPECT_LT(glm::length(glm::vec3(f.roots[k].position) - patch.position(uv)), 1e-6f) << "strand " << k;
    seen.emplace_back(f.roots[k].position);
  }
  // n_i strands with n_i distinct roots.
  for (std::size_t a = 0; a < seen.size(); ++a)
    for (std::size_t b = a + 1; b < seen.size(); ++b) EXPECT_GT(glm::length(seen[a] - seen[b]), 1e-5f);
}

TEST_F(FormationProperties, RootsLieOnTheHead) {
  const auto head = compute::makeProceduralHead();
  const auto patch = compute::ScalpPatch::fit(*head);
  const TestHair hair = makeTestHair(patch, {100, 100, 100, 100}, {4, 4, 4, 4}, 21u);
  const Formed f = form(context(), hair.layout, patch);
  // The patch is fitted a lift of 2 mm above the skin; between its nodes it stays within a few mm.
  for (std::size_t i = 0; i < f.roots.size(); ++i) {
    const float d = head->signedDistance(glm::vec3(f.roots[i].position));
    EXPECT_GE(d, -0.0005f) << "root " << i << " is inside the head";
    EXPECT_LE(d, 0.006f) << "root " << i << " floats above the head";
  }
}

TEST_F(FormationProperties, FuzzinessStaysInsideItsSphere) {
  const auto patch = capPatch();
  TestHair fuzzy = makeTestHair(patch, {30, 11}, {9, 15}, 17u);
  compute::HairLayout smooth = fuzzy.layout;
  for (auto& cp : smooth.controlPoints) cp.fuzziness = 0.0f;
  const Formed a = form(context(), fuzzy.layout, patch);
  const Formed b = form(context(), smooth, patch);
  std::size_t moved = 0;
  for (const auto& s : fuzzy.layout.strands) {
    const auto& w = fuzzy.layout.wisps[s.wisp];
    for (std::uint32_t j = 0; j < s.pointCount; ++j) {
      const float f = fuzzy.layout.controlPoints[w.firstControlPoint + j].fuzziness;
      const float d = glm::length(glm::vec3(a.strandPoints[s.firstPoint + j]) - glm::vec3(b.strandPoints[s.firstPoint + j]));
      EXPECT_LE(d, f * w.fuzzinessRadius + 1e-6f) << "strand " << s.imitatorIndex << " point " << j;
      if (s.imitatorIndex == 0 || j == 0) {
        EXPECT_EQ(d, 0.0f) << "skeletons and roots are never perturbed";
      }
      moved += d > 0.0f ? 1 : 0;
    }
  }
  EXPECT_GT(moved, 100u);
}

TEST_F(FormationProperties, SameHairTwiceIsBitIdentical) {
  const auto patch = capPatch();
  const TestHair hair = makeTestHair(patch, {64, 33, 7}, {20, 9, 31}, 99u);
  const Formed a = form(context(), hair.layout, patch);
  const Formed b = form(context(), hair.layout, patch);
  ASSERT_EQ(a.renderPoints.size(), b.renderPoints.size());
  EXPECT_EQ(std::memcmp(a.renderPoints.data(), b.renderPoints.data(), a.renderPoints.size() * sizeof(glm::vec4)), 0);
  for (const glm::vec4& p : a.renderPoints) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.w > 0.0f);
}

} // namespace
} // namespace hs::test
