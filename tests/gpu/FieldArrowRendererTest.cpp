// The force-field arrows are drawn straight from the field's device buffer: with one cell pushing
// +x and every other cell at rest, the pixels along that cell's arrow are arrow coloured (red, no
// blue), the pixels at the centres of cells without force and past the arrow's tip are not, no
// arrow colour appears anywhere else, and an arrow inside the head is hidden by the depth test.
#include <gtest/gtest.h>

#include "Barriers.h"
#include "FieldArrowRenderer.h"
#include "ForceFieldBuffers.h"
#include "FormationFixtures.h"
#include "GpuTest.h"
#include "HairRenderer.h"
#include "Head.h"
#include "WispFormation.h"

namespace hs::test {
namespace {

constexpr std::uint32_t kWidth = 320, kHeight = 240;
constexpr std::uint32_t kCells = 3;         // per axis
constexpr float kCellSize = 0.02f;          // scene units
constexpr float kStrength = 4.0f;           // the one cell's acceleration
const glm::uvec3 kForceCell{1, 1, 1};

std::uint32_t cellIndex(glm::uvec3 c) { return (c.z * kCells + c.y) * kCells + c.x; }

class FieldArrowRendererTest : public GpuTest {
protected:
  FieldArrowRendererTest()
      : mHead(compute::makeProceduralHead()), mPatch(compute::ScalpPatch::fit(*mHead)),
        mHair(makeTestHair(mPatch, {40, 40, 40}, {8, 8, 8}, 7u, true)),
        mCamera(compute::orbitCamera(mHead->skull().center, 0.6f, 0.0f, 0.0f, static_cast<int>(kWidth),
                                     static_cast<int>(kHeight))) {}

  // A kCells^3 grid centred on `centre`, with kStrength * +x in kForceCell and zero elsewhere,
  // drawn over the head and the test hair. Returns the grid and leaves the picture in mPixels.
  gpu::GridGpu render(glm::vec3 centre) {
    gpu::GridGpu grid{};
    grid.origin = glm::vec4(centre - glm::vec3(0.5f * kCells * kCellSize), 1.0f);
    grid.cellSize = glm::vec4(kCellSize, kCellSize, kCellSize, 0.0f);
    grid.cellsX = grid.cellsY = grid.cellsZ = kCells;
    compute::ForceFieldBuffers field(context(), grid, compute::sparseForceField(grid, {}, 0));
    std::vector<glm::vec4> forces(field.cellCount, glm::vec4(0.0f));
    forces[cellIndex(kForceCell)] = glm::vec4(kStrength, 0.0f, 0.0f, 0.0f);
    engine::uploadBuffer(context(), field.forces, forces.data(), forces.size() * sizeof(glm::vec4));

    compute::WispFormation formation(context(), mHair.layout, mPatch);
    app::HairRenderer renderer(context(), mHead->mesh(), mHair.layout, formation.buffers(), kWidth, kHeight);
    const app::FieldArrowRenderer arrows(context(), renderer, field, kStrength);
    context().submitAndWait([&](VkCommandBuffer cmd) {
      engine::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                            VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
      formation.record(cmd, nullptr);
      engine::computeToRender(cmd);
      renderer.record(cmd, mCamera, app::RenderStyle{}, [&](VkCommandBuffer c) { arrows.record(c); });
    });
    mPixels = renderer.readPixels();
    EXPECT_EQ(mPixels.size(), std::size_t{kWidth} * kHeight * 4);
    return grid;
  }

  glm::vec3 at(glm::ivec2 p) const {
    const std::size_t i = (static_cast<std::size_t>(p.y) * kWidth + static_cast<std::size_t>(p.x)) * 4;
    return glm::vec3(mPixels[i], mPixels[i + 1], mPixels[i + 2]) / 255.0f;
  }
  static bool isArrow(glm::vec3 c) { return c.r > 0.8f && c.b < 0.2f; }
  glm::ivec2 pixelOf(glm::vec3 world) const { return glm::ivec2(glm::floor(mCamera.project(world))); }
  static glm::vec3 centreOf(const gpu::GridGpu& grid, glm::uvec3 c) {
    return glm::vec3(grid.origin) + (glm::vec3(c) + 0.5f) * glm::vec3(grid.cellSize);
  }

  std::shared_ptr<const compute::Head> mHead;
  compute::ScalpPatch mPatch;
  TestHair mHair;
  compute::Camera mCamera;
  std::vector<std::uint8_t> mPixels;
};

TEST_F(FieldArrowRendererTest, OneArrowAlongTheForceOfItsCell) {
  // Half-way between the eye and the head: nothing in front of the arrows.
  const glm::vec3 centre = mCamera.eye + 0.3f * mCamera.forward() + glm::vec3(0.05f, 0.0f, 0.0f);
  const gpu::GridGpu grid = render(centre);
  if (mPixels.empty()) return;

  // The strongest arrow spans 1.5 cells (FieldArrowRenderer); its last 30 % is the head.
  const glm::vec3 tail = centreOf(grid, kForceCell);
  const glm::vec3 tip = tail + glm::vec3(1.5f * kCellSize, 0.0f, 0.0f);
  const glm::vec2 screenTail = mCamera.project(tail), screenTip = mCamera.project(tip);
  ASSERT_GT(glm::length(screenTip - screenTail), 20.0f) << "the arrow should be long on screen";
  for (float t = 0.05f; t <= 0.9f; t += 0.05f) {
    const glm::vec3 p = glm::mix(tail, tip, t);
    const glm::vec3 c = at(pixelOf(p));
    EXPECT_TRUE(isArrow(c)) << "t = " << t << " at pixel (" << pixelOf(p).x << ", " << pixelOf(p).y
                            << "): rgb " << c.r << " " << c.g << " " << c.b;
  }
  // Past the tip, and at the centres of the cells without force: no arrow.
  EXPECT_FALSE(isArrow(at(pixelOf(glm::mix(tail, tip, 1.3f)))));
  for (glm::uvec3 cell : {glm::uvec3(1, 0, 1), glm::uvec3(1, 2, 1), glm::uvec3(0, 0, 0), glm::uvec3(2, 2, 2),
                          glm::uvec3(0, 2, 1), glm::uvec3(2, 0, 0)}) {
    const glm::ivec2 px = pixelOf(centreOf(grid, cell));
    const glm::vec3 c = at(px);
    EXPECT_FALSE(isArrow(c)) << "zero-force cell (" << cell.x << ", " << cell.y << ", " << cell.z << ") at pixel ("
                             << px.x << ", " << px.y << "): rgb " << c.r << " " << c.g << " " << c.b;
  }
  // Zero-force cells draw nothing at all: every arrow-coloured pixel lies by the one arrow.
  const glm::vec2 lo = glm::min(screenTail, screenTip) - 8.0f, hi = glm::max(screenTail, screenTip) + 8.0f;
  std::size_t arrow = 0, stray = 0;
  for (int y = 0; y < static_cast<int>(kHeight); ++y)
    for (int x = 0; x < static_cast<int>(kWidth); ++x) {
      if (!isArrow(at({x, y}))) continue;
      const glm::vec2 p(static_cast<float>(x), static_cast<float>(y));
      const bool byArrow = glm::all(glm::greaterThanEqual(p, lo)) && glm::all(glm::lessThanEqual(p, hi));
      ++(byArrow ? arrow : stray);
    }
  EXPECT_GT(arrow, 40u);
  EXPECT_EQ(stray, 0u) << "arrow-coloured pixels away from the only arrow";
}

TEST_F(FieldArrowRendererTest, ArrowInsideTheHeadIsHidden) {
  render(mHead->skull().center);
  if (mPixels.empty()) return;
  std::size_t arrow = 0;
  for (int y = 0; y < static_cast<int>(kHeight); ++y)
    for (int x = 0; x < static_cast<int>(kWidth); ++x) arrow += isArrow(at({x, y})) ? 1 : 0;
  EXPECT_EQ(arrow, 0u) << "the head should hide an arrow inside it";
}

} // namespace
} // namespace hs::test
