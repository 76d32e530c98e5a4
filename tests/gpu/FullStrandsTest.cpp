// Full-strand mode: every formed strand becomes a simulated wisp of its own. At rest it must form
// exactly the hair of the skeleton-only model, and under a wind every strand moves on its own.
#include <cstring>

#include <gtest/gtest.h>

#include "FullStrands.h"
#include "GpuTest.h"
#include "Head.h"
#include "PhysicsFixtures.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

class FullStrands : public GpuTest {};

std::vector<glm::vec4> formedRenderPoints(engine::Context& context, const compute::PreparedScene& prepared) {
  compute::WispFormation formation(context, prepared.layout, prepared.patch);
  formation.run();
  return formation.buffers().readRenderPoints(context);
}

TEST_F(FullStrands, EveryStrandBecomesAWispThatFormsTheSameHairAtRest) {
  const auto head = compute::makeProceduralHead();
  const compute::Scene scene = makePhysicsScene(*head);
  compute::PreparedScene wisps = compute::prepareScene(scene, "full-strand test");
  const std::vector<glm::vec4> expected = formedRenderPoints(context(), wisps);
  const std::uint32_t strands = wisps.layout.strandCount();

  const compute::PreparedScene full = compute::expandToFullStrands(context(), std::move(wisps), scene);
  ASSERT_EQ(full.layout.wispCount(), strands);
  ASSERT_EQ(full.layout.strandCount(), strands);
  const std::vector<glm::vec4> formed = formedRenderPoints(context(), full);
  ASSERT_EQ(formed.size(), expected.size());
  for (std::size_t i = 0; i < formed.size(); ++i)
    ASSERT_LT(glm::length(glm::vec3(formed[i] - expected[i])), 1e-5f) << "render point " << i;
  for (std::size_t i = 0; i < formed.size(); ++i) ASSERT_NEAR(formed[i].w, expected[i].w, 1e-7f) << "width " << i;
}

TEST_F(FullStrands, UnderAWindImitatorsMoveOnTheirOwn) {
  const auto head = compute::makeProceduralHead();
  compute::Scene scene = makePhysicsScene(*head);
  scene.physics.fullStrands = true;
  scene.physics.fieldFalloffCells = 2;
  scene.forceStrokes.push_back(acrossTheHead(scene, *head, 300.0f, 0.0f));
  compute::PreparedScene full =
      compute::expandToFullStrands(context(), compute::prepareScene(scene, "full-strand test"), scene);
  PhysicsRig rig(context(), full, scene);
  const auto rest = rig.masses();
  rig.advance(30);
  const auto moved = rig.masses();
  // Strands of one wisp started as offsets of one skeleton; simulated separately, their masses now
  // move by different amounts.
  std::vector<float> tipMotion;
  for (const auto& w : full.layout.wisps) {
    const std::uint32_t tip = w.firstControlPoint + w.controlPointCount - 1;
    tipMotion.push_back(glm::length(glm::vec3(moved[tip].position - rest[tip].position)));
  }
  float lo = tipMotion.front(), hi = tipMotion.front();
  for (float m : tipMotion) lo = std::min(lo, m), hi = std::max(hi, m);
  EXPECT_GT(hi, 0.01f) << "the wind must move some strand tips by a centimetre";
  EXPECT_GT(hi - lo, 0.005f) << "strands must move independently";
  for (const auto& w : full.layout.wisps)
    EXPECT_EQ(std::memcmp(&moved[w.firstControlPoint].position, &rest[w.firstControlPoint].position, sizeof(glm::vec4)), 0)
        << "roots stay pinned";
}

} // namespace
} // namespace hs::test
