// Lockstep tests of the dynamics kernel: one dispatch of dynamics.comp (all sub-steps of a frame,
// with gravity, a force field, rest directions, lengths and head collision, then the control points
// rebuilt from the masses and the skeleton frames along them), from the same state as the CPU
// reference, compared element by element.
#include <gtest/gtest.h>

#include "Buffer.h"
#include "DynamicsBuffers.h"
#include "DynamicsPass.h"
#include "FormationFixtures.h"
#include "ForceField.h"
#include "ForceFieldBuffers.h"
#include "GpuTest.h"
#include "HairBuffers.h"
#include "Head.h"
#include "HeadDistanceBuffers.h"
#include "HeadDistanceField.h"
#include "PhysicsModel.h"
#include "DynamicsReference.h"
#include "ForceFieldReference.h"
#include "FormationReference.h"

namespace hs::test {
namespace {

namespace reference = compute::reference;

class DynamicsLockstep : public GpuTest {
protected:
  static void SetUpTestSuite() {
    sHead = compute::makeProceduralHead();
    sPatch = std::make_unique<compute::ScalpPatch>(compute::ScalpPatch::fit(*sHead));
    sField = std::make_unique<compute::HeadDistanceField>(*sHead, 48);
  }
  static void TearDownTestSuite() {
    sField.reset();
    sPatch.reset();
    sHead.reset();
  }
  static std::unique_ptr<compute::Head> sHead;
  static std::unique_ptr<compute::ScalpPatch> sPatch;
  static std::unique_ptr<compute::HeadDistanceField> sField;
};
std::unique_ptr<compute::Head> DynamicsLockstep::sHead;
std::unique_ptr<compute::ScalpPatch> DynamicsLockstep::sPatch;
std::unique_ptr<compute::HeadDistanceField> DynamicsLockstep::sField;

TEST_F(DynamicsLockstep, OneFrameOfDynamicsAndReconstructionMatchTheReference) {
  // 7 wisps (not a multiple of the workgroup size, so the bounds guard runs) of varied lengths;
  // the test strands are not kept out of the head, so collision has work to do.
  const TestHair hair = makeTestHair(*sPatch, {3, 1, 5, 2, 4, 1, 2}, {24, 2, 9, 31, 17, 5, 40}, 77u);
  const compute::HairLayout& layout = hair.layout;
  compute::PhysicsDesc physics;
  const float margin = physics.collisionMargin;
  auto pushOut = [&](glm::vec3 p) { return sField->pushOutside(p, margin); };
  compute::PhysicsModel model = compute::buildPhysicsModel(layout, hair.wisps, *sPatch, *sHead, physics, pushOut);
  model.params.useForceField = 1;

  // Moving start: every mass gets a seeded velocity.
  SeededRandom random{5u};
  for (gpu::MassGpu& m : model.masses) {
    const glm::vec3 v(random.next() - 0.5f, random.next() - 0.5f, random.next() - 0.5f);
    m.previous = m.position - glm::vec4(0.004f * v, 0.0f);
  }
  for (const auto& w : layout.wisps) model.masses[w.firstControlPoint].previous = model.masses[w.firstControlPoint].position;

  // A steady wind through a few cells of the field grid, with falloff.
  const gpu::GridGpu grid = compute::forceGrid(*sHead, 8);
  const glm::vec3 cell(grid.cellSize);
  const glm::vec3 origin(grid.origin);
  std::vector<gpu::ForceSegmentGpu> segments;
  for (int i = 0; i < 4; ++i) {
    gpu::ForceSegmentGpu s{};
    s.start = glm::vec4(origin + cell * glm::vec3(2.2f + static_cast<float>(i), 4.4f, 4.5f), 1.0f);
    s.end = s.start + glm::vec4(0.6f * cell.x, 0.1f * cell.y, 0.0f, 0.0f);
    s.strength = 80.0f;
    s.duration = 0.0f;
    segments.push_back(s);
  }
  const std::vector<glm::vec4> forces = reference::forceField(grid, segments, 0.0f, 2);

  compute::HairBuffers hairBuffers(context(), layout, *sPatch);
  compute::HeadDistanceBuffers headBuffers(context(), *sField);
  compute::ForceFieldBuffers fieldBuffers(context(), grid, compute::sparseForceField(grid, segments, 2));
  engine::uploadBuffer(context(), fieldBuffers.forces, forces.data(), forces.size() * sizeof(glm::vec4));
  std::vector<gpu::MassGpu> expected = model.masses;
  const reference::DynamicsEnvironment environment{
      [&](glm::vec3 p, glm::vec4& tangent) { return sField->stepOutside(p, margin, tangent); },
      [&](glm::vec3 p) { return reference::fieldForce(grid, forces, p); }};
  reference::dynamicsStep(layout, model.rest, model.rootFrames, model.params, model.sweeps, environment, expected);
  std::vector<gpu::ControlPointGpu> points = layout.controlPoints;
  reference::reconstruct(layout, model.rest, model.rootFrames, expected, points);

  // The kernel specialized for the layout's longest chain, and for the longest the kernel takes
  // (the masses past a chain's end are never touched), with and without the skeleton frames.
  const std::vector<std::pair<std::uint32_t, bool>> variants{
      {layout.longestSkeleton(), false}, {layout.longestSkeleton(), true}, {gpu::kMaxControlPoints, true}};
  for (const auto& [longest, frames] : variants) {
    compute::DynamicsBuffers dynamics(context(), model);
    const compute::DynamicsPass pass(context(), hairBuffers, dynamics, headBuffers, fieldBuffers, model.sweeps, longest,
                                     frames);
    SCOPED_TRACE("chains of up to " + std::to_string(pass.chainMasses()) + " masses" +
                 (frames ? ", with the skeleton frames" : ""));
    context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd); });
    EXPECT_TRUE(closeElements(engine::readBufferAs<gpu::MassGpu>(context(), dynamics.masses), expected, "mass", 2e-5f));
    const auto controlPoints = engine::readBufferAs<gpu::ControlPointGpu>(context(), hairBuffers.controlPoints);
    EXPECT_TRUE(closeElements(controlPoints, points, "control point", 2e-5f));
    // The skeleton frames along the control points the kernel rebuilt, as skeleton_frames.comp's
    // reference takes them (a frame's error grows as a segment's shrinks: from the kernel's own points).
    if (!frames) continue;
    compute::HairLayout rebuilt = layout;
    rebuilt.controlPoints = controlPoints;
    EXPECT_TRUE(closeElements(engine::readBufferAs<gpu::FrameGpu>(context(), hairBuffers.frames),
                              reference::skeletonFrames(rebuilt, reference::spiralRoots(layout, *sPatch)), "frame",
                              2e-5f));
  }
  std::size_t moved = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    moved += glm::length(glm::vec3(expected[i].position - model.masses[i].position)) > 1e-4f ? 1 : 0;
  EXPECT_GT(moved, expected.size() / 2) << "the case must move the masses";
}

TEST_F(DynamicsLockstep, ReconstructionAtRestGivesBackTheSketch) {
  const TestHair hair = makeTestHair(*sPatch, {2, 2, 2}, {12, 30, 7}, 8u);
  compute::PhysicsModel model =
      compute::buildPhysicsModel(hair.layout, hair.wisps, *sPatch, *sHead, compute::PhysicsDesc{}, {});
  compute::HairBuffers hairBuffers(context(), hair.layout, *sPatch);
  compute::DynamicsBuffers dynamics(context(), model);
  // No sweep: no step, only the control points rebuilt from the masses at rest.
  const compute::HeadDistanceBuffers head(context(), *sField);
  const gpu::GridGpu grid = compute::forceGrid(*sHead, 4);
  const compute::ForceFieldBuffers forces(context(), grid, compute::sparseForceField(grid, {}, 0));
  const compute::DynamicsPass pass(context(), hairBuffers, dynamics, head, forces, 0, hair.layout.longestSkeleton());
  context().submitAndWait([&](VkCommandBuffer cmd) { pass.record(cmd); });
  const auto points = engine::readBufferAs<gpu::ControlPointGpu>(context(), hairBuffers.controlPoints);
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_LT(glm::length(glm::vec3(points[i].position - hair.layout.controlPoints[i].position)), 2e-6f) << i;
}

} // namespace
} // namespace hs::test
