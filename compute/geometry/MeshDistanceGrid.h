// Signed distance to a triangle mesh, sampled once on a regular grid so that queries (the scalp
// fit, capture, collision) cost eight lookups instead of a search over thousands of triangles.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "Mesh.h"

namespace hs::compute {

class MeshDistanceGrid {
public:
  // `triangles` index `positions` (three per triangle) and should be wound counter-clockwise seen
  // from outside; the sign comes from angle-weighted pseudonormals (Bærentzen & Aanæs), which is
  // exact for a closed, consistently wound mesh and degrades gracefully near holes.
  MeshDistanceGrid(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& triangles,
                   int cellsAlongLongestAxis = kDefaultCells);

  // Trilinear sample of the grid; outside the grid, the distance to the grid box plus the value at
  // the nearest boundary point (an upper bound that keeps growing away from the head).
  float sample(glm::vec3 p) const;
  // Exact signed distance to the nearest triangle (what the grid nodes near the surface store).
  float exactDistance(glm::vec3 p) const;

  const Bounds& gridBounds() const { return mGridBounds; }
  float cellSize() const { return mCell; }
  glm::ivec3 cellCount() const { return mCells; }

  static constexpr int kDefaultCells = 80;
  // Nodes within this many cells of the surface store exact distances; farther ones propagated
  // distances (exact up to the rare case where the nearest triangle is not any neighbour's).
  static constexpr float kExactBandCells = 3.0f;

private:
  // Signed distance to the nearest triangle; `hint` (in: a triangle likely to be near, such as the
  // previous grid node's; out: the nearest) seeds the branch-and-bound search.
  struct SearchScratch { // reused between queries of one thread
    std::vector<std::pair<float, std::size_t>> blocks;
    std::vector<std::pair<float, std::size_t>> buckets;
    std::vector<std::uint32_t> stamp; // per triangle: the last query that tested it
    std::uint32_t query = 0;
  };
  struct Nearest {
    float signedDistance;
    glm::vec3 point;
  };
  // The nearest triangle point within maxDistance, if any.
  std::optional<Nearest> nearest(glm::vec3 p, float maxDistance, std::uint32_t& hint, SearchScratch& scratch) const;

  std::vector<glm::vec3> mPositions;
  std::vector<std::uint32_t> mTriangles;
  std::vector<glm::vec3> mFaceNormals;   // unit, per triangle
  std::vector<glm::vec3> mVertexNormals; // angle-weighted, per position
  std::vector<glm::vec3> mEdgeNormals;   // per triangle edge (3 per triangle): sum of both faces
  std::vector<glm::vec4> mTriangleSpheres; // centroid and radius enclosing each triangle

  // Bucket grid of triangles (compressed rows): triangles overlapping bucket b are
  // mBucketTriangles[mBucketStart[b] .. mBucketStart[b + 1]).
  glm::vec3 mBucketOrigin{0.0f};
  float mBucketSize = 1.0f;
  glm::ivec3 mBuckets{1};
  std::vector<std::uint32_t> mBucketStart;
  std::vector<std::uint32_t> mBucketTriangles;
  std::vector<Bounds> mBucketBoxes; // tight bounds of each bucket's triangles (empty: min > max)
  static constexpr int kBlock = 4;  // buckets per block side, the coarse level of the search
  glm::ivec3 mBlocks{1};
  std::vector<Bounds> mBlockBoxes;

  Bounds mGridBounds;
  float mCell = 1.0f;
  glm::ivec3 mCells{1}; // cells per axis; nodes are one more
  std::vector<float> mValues;
};

} // namespace hs::compute
