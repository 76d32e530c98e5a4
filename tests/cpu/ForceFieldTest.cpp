// GSFS (§4.1.2, Fig. 7) on the CPU: the force grid around a head, strokes lifted and cut at the
// cell walls, and the field of reference/ForceFieldReference (the GPU kernel's twin): a
// stroke pushes exactly the cells it crosses, gusts fade, steady winds stay, strokes add up, and
// bad input is refused by name.
// Longer than 400 lines because it is one unit's test (the force field on the CPU), case by case.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "ForceField.h"
#include "Head.h"
#include "ForceFieldReference.h"

namespace hs::compute {
namespace {

namespace reference = compute::reference;
using Cell = std::tuple<int, int, int>;

// An axis-aligned box as a head: bounds for the grid, a centre for the lifting plane.
class BoxHead : public Head {
public:
  BoxHead(glm::vec3 lo, glm::vec3 hi) : mLo(lo), mHi(hi) {
    for (int i = 0; i < 8; ++i)
      mMesh.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    mMesh.normals.assign(8, glm::vec3(0.0f, 1.0f, 0.0f));
    mSkull.center = 0.5f * (lo + hi);
    mDescription = "test box";
  }
  float signedDistance(glm::vec3 p) const override {
    const glm::vec3 q = glm::abs(p - 0.5f * (mLo + mHi)) - 0.5f * (mHi - mLo);
    return glm::length(glm::max(q, glm::vec3(0.0f))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
  }

private:
  glm::vec3 mLo;
  glm::vec3 mHi;
};

// 4 x 3 x 2 cells of 0.1 from the origin.
gpu::GridGpu smallGrid() {
  gpu::GridGpu g{};
  g.origin = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  g.cellSize = glm::vec4(0.1f, 0.1f, 0.1f, 0.0f);
  g.cellsX = 4;
  g.cellsY = 3;
  g.cellsZ = 2;
  return g;
}

std::size_t cellIndex(const gpu::GridGpu& g, Cell c) {
  const auto [x, y, z] = c;
  return (static_cast<std::size_t>(z) * g.cellsY + static_cast<std::size_t>(y)) * g.cellsX + static_cast<std::size_t>(x);
}

Cell cellOf(const gpu::GridGpu& g, glm::vec3 p) {
  const glm::vec3 rel = (p - glm::vec3(g.origin)) / glm::vec3(g.cellSize);
  return {static_cast<int>(std::floor(rel.x)), static_cast<int>(std::floor(rel.y)), static_cast<int>(std::floor(rel.z))};
}

glm::vec3 mid(const gpu::ForceSegmentGpu& s) { return 0.5f * (glm::vec3(s.start) + glm::vec3(s.end)); }

// A camera looking down -z at the small grid, so screen x runs along world +x.
Camera topCamera() {
  Camera c;
  c.eye = {0.2f, 0.15f, 1.0f};
  c.target = {0.2f, 0.15f, 0.0f};
  c.up = {0.0f, 1.0f, 0.0f};
  c.width = 800;
  c.height = 600;
  return c;
}

// A stroke whose samples, lifted onto the plane z = 0.05 (the box head's centre), land on `world`.
ForceStrokeDesc strokeThrough(const std::vector<glm::vec3>& world, float strength, float startTime,
                              float duration) {
  ForceStrokeDesc f;
  f.stroke.camera = topCamera();
  for (const glm::vec3& p : world) {
    StrokeSample s;
    s.screen = f.stroke.camera.project(p);
    f.stroke.samples.push_back(s);
  }
  f.strength = strength;
  f.startTime = startTime;
  f.duration = duration;
  return f;
}

const BoxHead& boxHead() {
  static const BoxHead head({0.1f, 0.05f, 0.0f}, {0.3f, 0.25f, 0.1f}); // centre (0.2, 0.15, 0.05)
  return head;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

TEST(ForceField, StrokeAlongXPushesExactlyTheCellsItCrosses) {
  const gpu::GridGpu grid = smallGrid();
  // Along +x at y = 0.15 (row 1), z = 0.05 (layer 0), from x = 0.05 to 0.25: by hand it crosses
  // cells (0,1,0), (1,1,0) and (2,1,0), and no other.
  const ForceStrokeDesc stroke = strokeThrough(
      {{0.05f, 0.15f, 0.05f}, {0.08f, 0.15f, 0.05f}, {0.12f, 0.15f, 0.05f}, {0.17f, 0.15f, 0.05f}, {0.25f, 0.15f, 0.05f}},
      40.0f, 0.0f, 0.0f);
  const auto segments = liftForceStroke(stroke, boxHead(), grid);
  ASSERT_EQ(segments.size(), 3u);
  const std::set<Cell> crossed{{0, 1, 0}, {1, 1, 0}, {2, 1, 0}};

  const auto forces = reference::forceField(grid, segments, 0.5f, 0);
  ASSERT_EQ(forces.size(), 24u);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) {
        const Cell c{x, y, z};
        const glm::vec4 f = forces[cellIndex(grid, c)];
        SCOPED_TRACE("cell (" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + ")");
        if (crossed.count(c)) {
          EXPECT_NEAR(f.x, 40.0f, 1e-3f);
          EXPECT_NEAR(f.y, 0.0f, 1e-3f);
          EXPECT_NEAR(f.z, 0.0f, 1e-3f);
        } else {
          EXPECT_EQ(f, glm::vec4(0.0f));
        }
        EXPECT_EQ(f.w, 0.0f);
      }

  // Masses: inside a crossed cell they are pushed along +x; anywhere else they feel nothing.
  EXPECT_NEAR(reference::fieldForce(grid, forces, {0.15f, 0.12f, 0.02f}).x, 40.0f, 1e-3f);
  for (const glm::vec3 p : {glm::vec3(0.35f, 0.15f, 0.05f), glm::vec3(0.15f, 0.05f, 0.05f),
                            glm::vec3(0.15f, 0.15f, 0.15f), glm::vec3(-0.01f, 0.15f, 0.05f),
                            glm::vec3(0.15f, 0.15f, 0.25f), glm::vec3(std::numeric_limits<float>::quiet_NaN())})
    EXPECT_EQ(reference::fieldForce(grid, forces, p), glm::vec3(0.0f)) << p.x << ", " << p.y << ", " << p.z;
}

TEST(ForceField, LiftedStrokeLiesOnThePlaneThroughTheHeadCentre) {
  const ForceStrokeDesc stroke = strokeThrough({{0.05f, 0.15f, 0.05f}, {0.35f, 0.15f, 0.05f}}, 1.0f, 0.0f, 1.0f);
  const auto segments = liftForceStroke(stroke, boxHead(), smallGrid());
  ASSERT_EQ(segments.size(), 4u);
  for (const auto& s : segments) {
    EXPECT_NEAR(s.start.z, 0.05f, 1e-5f);
    EXPECT_NEAR(s.end.z, 0.05f, 1e-5f);
    EXPECT_NEAR(s.start.y, 0.15f, 1e-5f);
  }
  EXPECT_NEAR(segments.front().start.x, 0.05f, 1e-5f);
  EXPECT_NEAR(segments.back().end.x, 0.35f, 1e-5f);
}

// Checks what splitAtCellWalls promises for any polyline.
void expectCellSegments(const gpu::GridGpu& grid, const std::vector<gpu::ForceSegmentGpu>& segments) {
  const glm::vec3 size(grid.cellSize);
  const float eps = 1e-5f;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    SCOPED_TRACE("segment " + std::to_string(i));
    const auto& s = segments[i];
    const auto [x, y, z] = cellOf(grid, mid(s));
    ASSERT_TRUE(x >= 0 && y >= 0 && z >= 0 && x < int(grid.cellsX) && y < int(grid.cellsY) && z < int(grid.cellsZ));
    const glm::vec3 lo = glm::vec3(grid.origin) + glm::vec3(x, y, z) * size;
    const glm::vec3 hi = lo + size;
    for (const glm::vec3 p : {glm::vec3(s.start), glm::vec3(s.end)})
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(p[k], lo[k] - eps) << "axis " << k;
        EXPECT_LE(p[k], hi[k] + eps) << "axis " << k;
      }
    EXPECT_GT(glm::length(glm::vec3(s.end) - glm::vec3(s.start)), 0.0f);
  }
}

float totalLength(const std::vector<gpu::ForceSegmentGpu>& segments) {
  float sum = 0.0f;
  for (const auto& s : segments) sum += glm::length(glm::vec3(s.end) - glm::vec3(s.start));
  return sum;
}

TEST(ForceField, SplitsAtEveryWallCrossing) {
  const gpu::GridGpu grid = smallGrid();
  // A straight diagonal: walls x = 0.1, 0.2, 0.3, y = 0.1, 0.2, z = 0.1; the z wall and the
  // x = 0.2 wall are crossed at the same point (t = 0.5), so 5 crossings and 6 segments.
  const glm::vec3 a(0.01f, 0.01f, 0.01f);
  const glm::vec3 b(0.39f, 0.29f, 0.19f);
  const std::vector<glm::vec3> line{a, a + 0.3f * (b - a), a + 0.8f * (b - a), b};
  const auto segments = splitAtCellWalls(line, grid, 5.0f, 1.0f, 2.0f);
  ASSERT_EQ(segments.size(), 6u);
  expectCellSegments(grid, segments);
  const std::vector<Cell> expected{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 1}, {2, 2, 1}, {3, 2, 1}};
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EXPECT_EQ(cellOf(grid, mid(segments[i])), expected[i]) << "segment " << i;
    EXPECT_EQ(segments[i].strength, 5.0f);
    EXPECT_EQ(segments[i].startTime, 1.0f);
    EXPECT_EQ(segments[i].duration, 2.0f);
    if (i > 0) {
      EXPECT_EQ(segments[i].start, segments[i - 1].end) << "segment " << i << " starts where the last ended";
    }
  }
  EXPECT_EQ(glm::vec3(segments.front().start), a);
  EXPECT_EQ(glm::vec3(segments.back().end), b);
  EXPECT_NEAR(totalLength(segments), glm::length(b - a), 1e-6f);
}

TEST(ForceField, PartsOutsideTheGridAreDropped) {
  const gpu::GridGpu grid = smallGrid();
  // Enters at x = 0, leaves at x = 0.4 (clipped length 0.4), goes out over the top (y = 0.3) and
  // comes back in: two runs.
  const std::vector<glm::vec3> line{{-0.2f, 0.15f, 0.05f}, {0.6f, 0.15f, 0.05f}, {0.35f, 0.45f, 0.05f},
                                    {0.35f, 0.25f, 0.05f}};
  const auto segments = splitAtCellWalls(line, grid, 1.0f, 0.0f, 0.0f);
  expectCellSegments(grid, segments);
  ASSERT_EQ(segments.size(), 5u);
  EXPECT_NEAR(segments[0].start.x, 0.0f, 1e-6f);
  EXPECT_NEAR(segments[3].end.x, 0.4f, 1e-6f);
  EXPECT_NEAR(totalLength({segments.begin(), segments.begin() + 4}), 0.4f, 1e-6f);
  EXPECT_NEAR(segments[4].start.y, 0.3f, 1e-6f);
  EXPECT_EQ(glm::vec3(segments[4].end), line.back());
  EXPECT_TRUE(splitAtCellWalls(std::vector<glm::vec3>{{-1, -1, -1}, {-1, 2, -1}}, grid, 1, 0, 0).empty());
}

TEST(ForceField, ABentStrokeGivesOneChordPerCellCrossing) {
  const gpu::GridGpu grid = smallGrid();
  // A zigzag with many samples: however many samples fall in a cell, the cell gets one segment,
  // from where the stroke enters it to where it leaves, so drawing slowly adds no force.
  std::vector<glm::vec3> zigzag;
  for (int i = 0; i <= 60; ++i) {
    const float u = static_cast<float>(i) / 60.0f;
    zigzag.push_back({0.02f + 0.36f * u, 0.15f + 0.1f * std::sin(9.0f * u), 0.05f + 0.04f * std::cos(7.0f * u)});
  }
  const auto segments = splitAtCellWalls(zigzag, grid, 1.0f, 0.0f, 0.0f);
  expectCellSegments(grid, segments);
  ASSERT_GE(segments.size(), 4u);
  for (std::size_t i = 1; i < segments.size(); ++i) {
    EXPECT_EQ(segments[i].start, segments[i - 1].end) << "segment " << i;
    EXPECT_NE(cellOf(grid, mid(segments[i])), cellOf(grid, mid(segments[i - 1]))) << "segment " << i;
  }
  EXPECT_EQ(glm::vec3(segments.front().start), zigzag.front());
  EXPECT_EQ(glm::vec3(segments.back().end), zigzag.back());

  // The same straight stroke with 2 or 40 samples gives the same field.
  const glm::vec3 a(0.03f, 0.12f, 0.05f), b(0.37f, 0.18f, 0.06f);
  std::vector<glm::vec3> dense;
  for (int i = 0; i <= 40; ++i) dense.push_back(a + (static_cast<float>(i) / 40.0f) * (b - a));
  const auto sparseField = reference::forceField(grid, splitAtCellWalls(std::vector{a, b}, grid, 3, 0, 0), 1.0f, 0);
  const auto denseField = reference::forceField(grid, splitAtCellWalls(dense, grid, 3, 0, 0), 1.0f, 0);
  for (std::size_t i = 0; i < sparseField.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(denseField[i][k], sparseField[i][k], 1e-4f) << "cell " << i;
}

TEST(ForceField, AStrokeLeavingByTheFaceItEnteredKeepsItsCell) {
  const gpu::GridGpu grid = smallGrid();
  // Into cell (1,1,0) through the wall x = 0.1 and back out through it: the chord between the two
  // crossings would lie on the wall, so the cell's two pieces are kept instead.
  const std::vector<glm::vec3> hook{{0.05f, 0.12f, 0.05f}, {0.15f, 0.15f, 0.05f}, {0.05f, 0.18f, 0.05f}};
  const auto segments = splitAtCellWalls(hook, grid, 1.0f, 0.0f, 0.0f);
  expectCellSegments(grid, segments);
  const std::vector<Cell> expected{{0, 1, 0}, {1, 1, 0}, {1, 1, 0}, {0, 1, 0}};
  ASSERT_EQ(segments.size(), expected.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EXPECT_EQ(cellOf(grid, mid(segments[i])), expected[i]) << "segment " << i;
    const glm::vec3 rel = mid(segments[i]) / 0.1f;
    EXPECT_GT(std::abs(rel.x - std::round(rel.x)), 1e-3f) << "segment " << i << " midpoint on a wall";
  }
  EXPECT_NEAR(totalLength(segments), 2.0f * glm::length(hook[1] - hook[0]), 1e-6f);
}

TEST(ForceField, GustFadesAndSteadyWindStays) {
  const gpu::GridGpu grid = smallGrid();
  const Cell cell{1, 1, 0};
  const glm::vec3 a(0.12f, 0.15f, 0.05f), b(0.18f, 0.15f, 0.05f);
  const std::vector<gpu::ForceSegmentGpu> gust{forceSegment(a, b, 10.0f, 1.0f, 2.0f)};
  const auto at = [&](const std::vector<gpu::ForceSegmentGpu>& s, float time) {
    return reference::forceField(grid, s, time, 0)[cellIndex(grid, cell)].x;
  };
  EXPECT_EQ(at(gust, 0.5f), 0.0f);  // before it starts
  EXPECT_EQ(at(gust, 1.0f), 10.0f); // full strength at the start
  EXPECT_FLOAT_EQ(at(gust, 2.0f), 5.0f); // half faded
  EXPECT_FLOAT_EQ(at(gust, 2.5f), 2.5f);
  EXPECT_EQ(at(gust, 3.0f), 0.0f);  // gone
  EXPECT_EQ(at(gust, 10.0f), 0.0f); // and stays gone

  for (const float duration : {0.0f, -1.0f}) {
    const std::vector<gpu::ForceSegmentGpu> steady{forceSegment(a, b, 10.0f, 1.0f, duration)};
    EXPECT_EQ(at(steady, 0.99f), 0.0f);
    EXPECT_EQ(at(steady, 1.0f), 10.0f);
    EXPECT_EQ(at(steady, 1000.0f), 10.0f);
  }
}

TEST(ForceField, StrokesAddUp) {
  const gpu::GridGpu grid = smallGrid();
  const std::size_t cell = cellIndex(grid, {1, 1, 0});
  const glm::vec3 a(0.12f, 0.15f, 0.05f), b(0.18f, 0.15f, 0.05f), c(0.15f, 0.12f, 0.05f), d(0.15f, 0.18f, 0.05f);
  const auto both = reference::forceField(grid, std::vector{forceSegment(a, b, 3.0f, 0, 0), forceSegment(c, d, 4.0f, 0, 0)}, 1, 0);
  EXPECT_FLOAT_EQ(both[cell].x, 3.0f);
  EXPECT_FLOAT_EQ(both[cell].y, 4.0f);
  const auto opposite = reference::forceField(grid, std::vector{forceSegment(a, b, 3.0f, 0, 0), forceSegment(b, a, 3.0f, 0, 0)}, 1, 0);
  EXPECT_EQ(glm::vec3(opposite[cell]), glm::vec3(0.0f));

  // Whole strokes: liftForceStrokes concatenates, and two equal strokes double the field.
  const ForceStrokeDesc one = strokeThrough({{0.05f, 0.15f, 0.05f}, {0.25f, 0.15f, 0.05f}}, 2.0f, 0.0f, 0.0f);
  const std::vector<ForceStrokeDesc> two{one, one};
  const auto single = liftForceStroke(one, boxHead(), grid);
  const auto doubled = liftForceStrokes(two, boxHead(), grid);
  ASSERT_EQ(doubled.size(), 2 * single.size());
  const auto f1 = reference::forceField(grid, single, 0.0f, 0);
  const auto f2 = reference::forceField(grid, doubled, 0.0f, 0);
  for (std::size_t i = 0; i < f1.size(); ++i) EXPECT_FLOAT_EQ(f2[i].x, 2.0f * f1[i].x) << "cell " << i;
}

// A stroke drawn "through" acts on every cell under it as its camera saw it, at every depth of the
// grid, not only on the plane through the head's centre: here both z layers under the stroke.
TEST(ForceField, AStrokeThroughTheGridPushesEveryLayerUnderIt) {
  const gpu::GridGpu grid = smallGrid();
  ForceStrokeDesc stroke = strokeThrough({{0.05f, 0.15f, 0.05f}, {0.15f, 0.15f, 0.05f}, {0.25f, 0.15f, 0.05f}},
                                         40.0f, 0.0f, 0.0f);
  const auto onPlane = reference::forceField(grid, liftForceStroke(stroke, boxHead(), grid), 0.5f, 0);
  stroke.depth = ForceStrokeDesc::Depth::Through;
  const auto segments = liftForceStroke(stroke, boxHead(), grid);
  const auto through = reference::forceField(grid, segments, 0.5f, 0);
  std::set<int> layers;
  for (const auto& seg : segments) layers.insert(static_cast<int>(0.5f * (seg.start.z + seg.end.z) / 0.1f));
  EXPECT_EQ(layers, (std::set<int>{0, 1})) << "one lifted copy per layer of cells in depth";
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) {
        SCOPED_TRACE("cell (" + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) + ")");
        const bool under = y == 1 && x <= 2;
        EXPECT_NEAR(through[cellIndex(grid, {x, y, z})].x, under ? 40.0f : 0.0f, 1e-3f);
        EXPECT_NEAR(onPlane[cellIndex(grid, {x, y, z})].x, under && z == 0 ? 40.0f : 0.0f, 1e-3f);
      }
  // Seen at a slant, cells are crossed on one or two planes: none feels more than the stroke's
  // strength, and every layer has cells that feel all of it.
  ForceStrokeDesc slanted = stroke;
  slanted.stroke.camera.eye = {0.2f + 0.6f, 0.15f, 0.8f};
  for (auto& sample : slanted.stroke.samples) sample.screen = slanted.stroke.camera.project(
      glm::vec3(0.05f + 0.1f * static_cast<float>(&sample - slanted.stroke.samples.data()), 0.15f, 0.05f));
  const auto slantedField = reference::forceField(grid, liftForceStroke(slanted, boxHead(), grid), 0.5f, 0);
  std::set<int> fullLayers;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) {
        const float f = glm::length(glm::vec3(slantedField[cellIndex(grid, {x, y, z})]));
        EXPECT_LE(f, 40.0f + 1e-3f) << "cell (" << x << "," << y << "," << z << ")";
        if (f > 40.0f - 1e-3f) fullLayers.insert(z);
      }
  EXPECT_EQ(fullLayers, (std::set<int>{0, 1}));
}

TEST(ForceField, FalloffReachesNeighbourCellsWithLessWeight) {
  const gpu::GridGpu grid = smallGrid();
  const std::vector<gpu::ForceSegmentGpu> s{forceSegment({0.12f, 0.15f, 0.05f}, {0.18f, 0.15f, 0.05f}, 6.0f, 0, 0)};
  const auto none = reference::forceField(grid, s, 0.0f, 0);
  const auto one = reference::forceField(grid, s, 0.0f, 1);
  const auto two = reference::forceField(grid, s, 0.0f, 2);
  EXPECT_FLOAT_EQ(one[cellIndex(grid, {1, 1, 0})].x, 6.0f);
  EXPECT_FLOAT_EQ(one[cellIndex(grid, {0, 0, 1})].x, 3.0f); // Chebyshev distance 1: weight 1/2
  EXPECT_FLOAT_EQ(one[cellIndex(grid, {2, 2, 0})].x, 3.0f);
  EXPECT_EQ(one[cellIndex(grid, {3, 1, 0})].x, 0.0f);       // distance 2
  EXPECT_EQ(none[cellIndex(grid, {0, 1, 0})].x, 0.0f);
  EXPECT_FLOAT_EQ(two[cellIndex(grid, {3, 1, 0})].x, 2.0f); // distance 2 of 2: weight 1/3
  EXPECT_FLOAT_EQ(two[cellIndex(grid, {2, 1, 1})].x, 4.0f); // distance 1 of 2: weight 2/3
}

TEST(ForceField, GridPadsTheHeadWithCubicCells) {
  const BoxHead head({-0.1f, -0.12f, -0.1f}, {0.1f, 0.14f, 0.11f}); // largest extent 0.26 (y)
  const gpu::GridGpu g = forceGrid(head, 24);
  EXPECT_EQ(g.cellsY, 24u);
  EXPECT_FLOAT_EQ(g.cellSize.x, 0.26f * 1.5f / 24.0f);
  EXPECT_EQ(g.cellSize.x, g.cellSize.y);
  EXPECT_EQ(g.cellSize.x, g.cellSize.z);
  const glm::vec3 lo(g.origin);
  const glm::vec3 hi = lo + glm::vec3(g.cellsX, g.cellsY, g.cellsZ) * glm::vec3(g.cellSize);
  const glm::vec3 pad(0.25f * 0.26f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LE(lo[k], head.mesh().bounds().min[k] - pad[k] + 1e-5f) << "axis " << k;
    EXPECT_GE(hi[k], head.mesh().bounds().max[k] + pad[k] - 1e-5f) << "axis " << k;
  }
  EXPECT_LE(g.cellsX, 24u);
  EXPECT_LE(g.cellsZ, 24u);
  const gpu::GridGpu one = forceGrid(head, 1);
  EXPECT_EQ(one.cellsX * one.cellsY * one.cellsZ, 1u);
  EXPECT_EQ(forceGrid(head, 256).cellsY, 256u);
}

TEST(ForceField, BadInputIsRefusedByName) {
  const gpu::GridGpu grid = smallGrid();
  EXPECT_EQ(messageOf([&] { forceGrid(boxHead(), 0); }),
            "force grid resolution: expected an integer in [1, 256], got 0");
  EXPECT_EQ(messageOf([&] { forceGrid(boxHead(), 10000); }),
            "force grid resolution: expected an integer in [1, 256], got 10000");

  ForceStrokeDesc stroke = strokeThrough({{0.05f, 0.15f, 0.05f}, {0.15f, 0.15f, 0.05f}, {0.25f, 0.15f, 0.05f}}, 1, 0, 0);
  ForceStrokeDesc onePoint = stroke;
  onePoint.stroke.samples.resize(1);
  EXPECT_CONTAINS(messageOf([&] { liftForceStroke(onePoint, boxHead(), grid); }),
                  "a force stroke needs at least 2 samples");
  ForceStrokeDesc nanSample = stroke;
  nanSample.stroke.samples[2].screen.y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_CONTAINS(messageOf([&] { liftForceStroke(nanSample, boxHead(), grid); }), "sample 2 is not a finite");
  ForceStrokeDesc nanStrength = stroke;
  nanStrength.strength = std::numeric_limits<float>::infinity();
  EXPECT_CONTAINS(messageOf([&] { liftForceStroke(nanStrength, boxHead(), grid); }), "strength must be finite");
  ForceStrokeDesc behind = stroke;
  behind.stroke.camera.eye.z = -1.0f; // looks down -z from below the grid, away from the head
  behind.stroke.camera.target.z = -2.0f;
  EXPECT_CONTAINS(messageOf([&] { liftForceStroke(behind, boxHead(), grid); }), "not in front of the stroke's camera");
  const std::vector<ForceStrokeDesc> strokes{stroke, nanSample};
  EXPECT_CONTAINS(messageOf([&] { liftForceStrokes(strokes, boxHead(), grid); }), "forceStrokes[1]: ");

  gpu::GridGpu empty = grid;
  empty.cellsY = 0;
  EXPECT_CONTAINS(messageOf([&] { splitAtCellWalls(std::vector<glm::vec3>{{0, 0, 0}, {1, 1, 1}}, empty, 1, 0, 0); }),
                  "expected at least one cell along each axis, got 4x0x2");
}

} // namespace
} // namespace hs::compute
