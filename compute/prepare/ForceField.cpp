// GSFS at input time: the force grid over the head and a stroke lifted and cut at the cell walls
// (Fig. 7: "the intersection points of the GSFS and the walls of the grid are found and a force
// vector between these points is formed").
#include "ForceField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <sstream>
#include <stdexcept>
#include <string>

#include "Head.h"

namespace hs::compute {
namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string describe(glm::vec3 v) {
  std::ostringstream s;
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

glm::uvec3 cellCounts(const gpu::GridGpu& grid) { return {grid.cellsX, grid.cellsY, grid.cellsZ}; }

void checkGrid(const gpu::GridGpu& grid) {
  const glm::vec3 size(grid.cellSize);
  if (grid.cellsX == 0 || grid.cellsY == 0 || grid.cellsZ == 0)
    throw std::invalid_argument("force grid: expected at least one cell along each axis, got " +
                                std::to_string(grid.cellsX) + "x" + std::to_string(grid.cellsY) + "x" +
                                std::to_string(grid.cellsZ));
  if (!finite(glm::vec3(grid.origin)) || !finite(size) || !(size.x > 0.0f && size.y > 0.0f && size.z > 0.0f))
    throw std::invalid_argument("force grid: expected a finite origin and positive cell sizes, got origin " +
                                describe(glm::vec3(grid.origin)) + ", cell size " + describe(size));
}

// The point at parameter t of a -> b; the ends are returned exactly so that consecutive pieces of
// a polyline share their endpoints bit for bit.
glm::vec3 pointAt(glm::vec3 a, glm::vec3 b, float t) {
  if (t == 0.0f) return a;
  if (t == 1.0f) return b;
  return a + t * (b - a);
}

// Parameters in [0,1] of a -> b that lie inside the grid box (slab clipping); empty if none.
std::optional<std::pair<float, float>> clipToBox(glm::vec3 a, glm::vec3 b, glm::vec3 lo, glm::vec3 hi) {
  float t0 = 0.0f;
  float t1 = 1.0f;
  const glm::vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0f) {
      if (a[k] < lo[k] || a[k] > hi[k]) return std::nullopt;
      continue;
    }
    float tA = (lo[k] - a[k]) / d[k];
    float tB = (hi[k] - a[k]) / d[k];
    if (tA > tB) std::swap(tA, tB);
    t0 = std::max(t0, tA);
    t1 = std::min(t1, tB);
  }
  if (!(t0 < t1)) return std::nullopt;
  return std::make_pair(t0, t1);
}

} // namespace

gpu::ForceSegmentGpu forceSegment(glm::vec3 a, glm::vec3 b, float strength, float startTime, float duration) {
  gpu::ForceSegmentGpu s{};
  s.start = glm::vec4(a, 1.0f);
  s.end = glm::vec4(b, 1.0f);
  s.strength = strength;
  s.startTime = startTime;
  s.duration = duration;
  return s;
}

gpu::GridGpu forceGrid(const Head& head, std::uint32_t resolution) {
  if (resolution < kMinForceGridResolution || resolution > kMaxForceGridResolution)
    throw std::invalid_argument("force grid resolution: expected an integer in [" +
                                std::to_string(kMinForceGridResolution) + ", " +
                                std::to_string(kMaxForceGridResolution) + "], got " + std::to_string(resolution));
  const Bounds bounds = head.mesh().bounds();
  const glm::vec3 extent = bounds.extent();
  const float largest = std::max({extent.x, extent.y, extent.z});
  if (!(largest > 0.0f) || !std::isfinite(largest) || !finite(bounds.center()))
    throw std::invalid_argument("force grid: the head mesh (" + head.description() +
                                ") has no finite extent to put a grid around");
  const float pad = 0.25f * largest;
  const glm::vec3 padded = extent + glm::vec3(2.0f * pad);
  const float cell = (largest + 2.0f * pad) / static_cast<float>(resolution);

  glm::uvec3 cells;
  for (int k = 0; k < 3; ++k) {
    // The small allowance keeps the longest side at exactly `resolution` cells despite rounding.
    const float needed = std::ceil(padded[k] / cell - 1e-4f);
    cells[k] = std::clamp(static_cast<std::uint32_t>(std::max(needed, 1.0f)), 1u, resolution);
  }
  gpu::GridGpu grid{};
  grid.origin = glm::vec4(bounds.center() - 0.5f * cell * glm::vec3(cells), 1.0f);
  grid.cellSize = glm::vec4(cell, cell, cell, 0.0f);
  grid.cellsX = cells.x;
  grid.cellsY = cells.y;
  grid.cellsZ = cells.z;
  return grid;
}

std::vector<gpu::ForceSegmentGpu> splitAtCellWalls(std::span<const glm::vec3> polyline, const gpu::GridGpu& grid,
                                                   float strength, float startTime, float duration) {
  checkGrid(grid);
  for (std::size_t i = 0; i < polyline.size(); ++i)
    if (!finite(polyline[i]))
      throw std::invalid_argument("force stroke: point " + std::to_string(i) + " is not finite: " +
                                  describe(polyline[i]));

  const glm::vec3 origin(grid.origin);
  const glm::vec3 size(grid.cellSize);
  const glm::uvec3 cells = cellCounts(grid);
  const glm::vec3 boxMax = origin + glm::vec3(cells) * size;
  const float minLength = kMinForceSegmentCells * std::min({size.x, size.y, size.z});
  const auto cellOf = [&](glm::vec3 p) {
    const glm::vec3 rel = (p - origin) / size;
    return glm::min(glm::ivec3(glm::max(glm::floor(rel), glm::vec3(0.0f))), glm::ivec3(cells) - glm::ivec3(1));
  };
  // True when p is in `cell`, clear of its walls by a sliver, so that the kernel, which finds a
  // segment's cell from its midpoint, cannot round it into a neighbour.
  const auto clearlyIn = [&](glm::vec3 p, glm::ivec3 cell) {
    const glm::vec3 rel = (p - origin) / size - glm::vec3(cell);
    return glm::all(glm::greaterThanEqual(rel, glm::vec3(kMinForceSegmentCells))) &&
           glm::all(glm::lessThanEqual(rel, glm::vec3(1.0f - kMinForceSegmentCells)));
  };

  std::vector<gpu::ForceSegmentGpu> out;
  const auto emit = [&](glm::vec3 a, glm::vec3 b) { out.push_back(forceSegment(a, b, strength, startTime, duration)); };

  // The crossing of the current cell: where the stroke entered it, the polyline vertices since,
  // and the cell itself once a piece longer than a sliver has been seen in it.
  bool inside = false;
  bool haveCell = false;
  glm::ivec3 cell(0);
  std::vector<glm::vec3> path;
  // Ends the crossing at q: normally one chord from entry to exit, Fig. 7's "force vector between
  // these points"; if the chord would run along a wall (the stroke left through the face it came
  // in by), its midpoint belongs to no cell for sure, so the pieces of the path are emitted instead.
  const auto closeAt = [&](glm::vec3 q) {
    if (haveCell && glm::length(q - path.front()) > minLength) {
      if (clearlyIn(0.5f * (path.front() + q), cell)) {
        emit(path.front(), q);
      } else {
        path.push_back(q);
        glm::vec3 from = path.front();
        for (std::size_t i = 1; i < path.size(); ++i) {
          if (glm::length(path[i] - from) <= minLength) continue;
          emit(from, path[i]);
          from = path[i];
        }
      }
    }
    path.assign(1, q);
    haveCell = false;
  };

  std::vector<float> cuts;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const glm::vec3 a = polyline[i];
    const glm::vec3 b = polyline[i + 1];
    const auto clipped = clipToBox(a, b, origin, boxMax);
    if (!clipped) {
      if (inside) closeAt(a);
      inside = false;
      continue;
    }
    const auto [t0, t1] = *clipped;
    if (inside && t0 > 0.0f) closeAt(a);
    if (!inside || t0 > 0.0f) {
      path.assign(1, pointAt(a, b, t0));
      haveCell = false;
      inside = true;
    }

    // The piece's parameters at the grid box and at every interior wall between its ends.
    cuts.assign({t0, t1});
    const glm::vec3 d = b - a;
    for (int k = 0; k < 3; ++k) {
      if (d[k] == 0.0f) continue;
      const float lo = (std::min(a[k], b[k]) - origin[k]) / size[k];
      const float hi = (std::max(a[k], b[k]) - origin[k]) / size[k];
      const float first = std::max(std::ceil(lo), 1.0f);
      const float last = std::min(std::floor(hi), static_cast<float>(cells[k]) - 1.0f);
      for (float w = first; w <= last; w += 1.0f) {
        const float t = (origin[k] + w * size[k] - a[k]) / d[k];
        if (t > t0 && t < t1) cuts.push_back(t);
      }
    }
    std::sort(cuts.begin(), cuts.end());

    // Between consecutive cuts the piece is in one cell; a new cell ends the crossing. Slivers
    // decide nothing: they stay with the cell before them.
    for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
      const glm::vec3 from = pointAt(a, b, cuts[j]);
      const glm::vec3 to = pointAt(a, b, cuts[j + 1]);
      if (glm::length(to - from) <= minLength) continue;
      const glm::ivec3 c = cellOf(0.5f * (from + to));
      if (haveCell && c != cell) closeAt(from);
      if (!haveCell) {
        cell = c;
        haveCell = true;
      }
    }
    // A vertex inside a cell is not an intersection with a wall: the crossing runs on, so a slowly
    // drawn stroke, with many samples in one cell, gives that cell no more force than a quick one.
    if (t1 < 1.0f) {
      closeAt(pointAt(a, b, t1)); // leaves the grid
      inside = false;
    } else {
      path.push_back(b);
    }
  }
  if (inside) closeAt(polyline.back());
  return out;
}

std::vector<gpu::ForceSegmentGpu> liftForceStroke(const ForceStrokeDesc& stroke, const Head& head,
                                                  const gpu::GridGpu& grid) {
  const auto& samples = stroke.stroke.samples;
  if (samples.size() < 2)
    throw std::invalid_argument("a force stroke needs at least 2 samples, got " + std::to_string(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const glm::vec2 p = samples[i].screen;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      std::ostringstream s;
      s << "force stroke: sample " << i << " is not a finite pixel position: (" << p.x << ", " << p.y << ")";
      throw std::invalid_argument(s.str());
    }
  }
  const auto checkFinite = [](float v, const char* name) {
    if (!std::isfinite(v)) {
      std::ostringstream s;
      s << "force stroke: " << name << " must be finite, got " << v;
      throw std::invalid_argument(s.str());
    }
  };
  checkFinite(stroke.strength, "strength");
  checkFinite(stroke.startTime, "startTime");
  checkFinite(stroke.duration, "duration");

  // The invisible plane through the head's centre facing the camera, as in capture (§3.2).
  const Camera& camera = stroke.stroke.camera;
  const glm::vec3 center = head.skull().center;
  const glm::vec3 normal = camera.forward();
  // The samples on the plane facing the camera `offset` behind the head's centre; nothing when a
  // sample's ray does not reach it in front of the camera.
  const auto lift = [&](float offset) -> std::optional<std::vector<glm::vec3>> {
    const glm::vec3 onPlane = center + offset * normal;
    std::vector<glm::vec3> points;
    points.reserve(samples.size());
    for (const StrokeSample& sample : samples) {
      const Ray ray = camera.rayThroughPixel(sample.screen);
      const float denominator = glm::dot(ray.direction, normal);
      const float t = glm::dot(onPlane - ray.origin, normal) / denominator;
      const glm::vec3 p = ray.origin + t * ray.direction;
      if (!(denominator > 0.0f) || !(t > 0.0f) || !finite(p)) return std::nullopt;
      points.push_back(p);
    }
    return points;
  };
  const auto atCentre = lift(0.0f);
  if (!atCentre)
    throw std::invalid_argument("force stroke: its samples cannot be lifted: the head centre " + describe(center) +
                                " is not in front of the stroke's camera");
  if (stroke.depth == ForceStrokeDesc::Depth::Plane)
    return splitAtCellWalls(*atCentre, grid, stroke.strength, stroke.startTime, stroke.duration);

  // Through: the same lift on planes half a cell apart across the whole grid box in depth, so no
  // cell the stroke covers on screen lies between two planes. A cell crossed on several planes
  // would feel the stroke as often, and a plane lying on a cell wall can cut its crossing into
  // pieces; each segment is weighted by 1 / (planes crossing its cell x that plane's pieces in it),
  // so every covered cell feels `strength` once, along the planes' mean direction.
  const glm::vec3 size(grid.cellSize);
  const float step = 0.5f * std::min({size.x, size.y, size.z});
  const glm::vec3 low(grid.origin);
  const glm::ivec3 cells(static_cast<int>(grid.cellsX), static_cast<int>(grid.cellsY), static_cast<int>(grid.cellsZ));
  const glm::vec3 high = low + size * glm::vec3(cells);
  float nearest = std::numeric_limits<float>::infinity(), farthest = -nearest;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? high.x : low.x, (corner & 2) ? high.y : low.y, (corner & 4) ? high.z : low.z);
    const float depth = glm::dot(p - center, normal);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  // The cell a segment belongs to, as force_field.comp finds it: the one holding its midpoint.
  const auto cellOf = [&](const gpu::ForceSegmentGpu& seg) {
    const glm::vec3 rel = (0.5f * (glm::vec3(seg.start) + glm::vec3(seg.end)) - low) / size;
    const glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor(rel)), glm::ivec3(0), cells - 1);
    return (static_cast<std::size_t>(c.z) * cells.y + c.y) * cells.x + c.x;
  };
  std::vector<gpu::ForceSegmentGpu> segments;
  std::vector<std::size_t> cellOfSegment;
  std::vector<std::uint32_t> pieceCount; // per segment: its plane's pieces in its cell (set below)
  std::vector<std::uint32_t> planesInCell(static_cast<std::size_t>(cells.x) * cells.y * cells.z, 0);
  for (int k = static_cast<int>(std::ceil(nearest / step)); k <= static_cast<int>(std::floor(farthest / step)); ++k) {
    const auto points = lift(static_cast<float>(k) * step);
    if (!points) continue; // that plane is behind the camera
    const std::size_t first = segments.size();
    std::map<std::size_t, std::uint32_t> pieces; // this plane's pieces per cell
    for (const gpu::ForceSegmentGpu& seg : splitAtCellWalls(*points, grid, stroke.strength, stroke.startTime,
                                                            stroke.duration)) {
      const std::size_t cell = cellOf(seg);
      if (pieces[cell]++ == 0) ++planesInCell[cell];
      segments.push_back(seg);
      cellOfSegment.push_back(cell);
    }
    for (std::size_t i = first; i < segments.size(); ++i) pieceCount.push_back(pieces[cellOfSegment[i]]);
  }
  for (std::size_t i = 0; i < segments.size(); ++i)
    segments[i].strength /= static_cast<float>(planesInCell[cellOfSegment[i]] * pieceCount[i]);
  return segments;
}

std::vector<gpu::ForceSegmentGpu> liftForceStrokes(std::span<const ForceStrokeDesc> strokes, const Head& head,
                                                   const gpu::GridGpu& grid) {
  std::vector<gpu::ForceSegmentGpu> all;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    try {
      const auto segments = liftForceStroke(strokes[i], head, grid);
      all.insert(all.end(), segments.begin(), segments.end());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("forceStrokes[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return all;
}

} // namespace hs::compute
