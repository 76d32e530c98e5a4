// Builds the signed distance grid of a mesh: exact point-triangle distances found through a bucket
// grid of triangles, signed by angle-weighted pseudonormals, evaluated at every grid node in
// parallel. ~17k faces at 80 cells take a fraction of a second.
// Longer than 400 lines because it is one algorithm (bucketed exact distances, pseudonormal signs,
// the grid built and sampled) that reads best whole.
#include "MeshDistanceGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <unordered_map>

#include "TriangleClosest.h"

namespace hs::compute {
namespace {

float angleAt(glm::vec3 corner, glm::vec3 p, glm::vec3 q) {
  const glm::vec3 u = p - corner;
  const glm::vec3 v = q - corner;
  const float lu = glm::length(u);
  const float lv = glm::length(v);
  if (!(lu > 0.0f) || !(lv > 0.0f)) {
    return 0.0f;
  }
  return std::acos(std::clamp(glm::dot(u, v) / (lu * lv), -1.0f, 1.0f));
}

} // namespace

MeshDistanceGrid::MeshDistanceGrid(const std::vector<glm::vec3>& positions,
                                   const std::vector<std::uint32_t>& triangles, int cellsAlongLongestAxis)
    : mPositions(positions), mTriangles(triangles) {
  const std::size_t triangleCount = mTriangles.size() / 3;
  mTriangles.resize(triangleCount * 3);

  // Pseudonormals. An edge is keyed by its two vertex indices, so the mesh must share vertices
  // between faces (the OBJ loader welds by position index for exactly this reason).
  mFaceNormals.resize(triangleCount);
  mVertexNormals.assign(mPositions.size(), glm::vec3(0.0f));
  mEdgeNormals.assign(triangleCount * 3, glm::vec3(0.0f));
  std::unordered_map<std::uint64_t, glm::vec3> edgeSums;
  const auto edgeKey = [](std::uint32_t i, std::uint32_t j) {
    return (static_cast<std::uint64_t>(std::min(i, j)) << 32) | std::max(i, j);
  };
  for (std::size_t t = 0; t < triangleCount; ++t) {
    const std::uint32_t* v = &mTriangles[3 * t];
    const glm::vec3 a = mPositions[v[0]];
    const glm::vec3 b = mPositions[v[1]];
    const glm::vec3 c = mPositions[v[2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    mFaceNormals[t] = len > 0.0f ? n / len : glm::vec3(0.0f);
    mVertexNormals[v[0]] += angleAt(a, b, c) * mFaceNormals[t];
    mVertexNormals[v[1]] += angleAt(b, c, a) * mFaceNormals[t];
    mVertexNormals[v[2]] += angleAt(c, a, b) * mFaceNormals[t];
    for (int e = 0; e < 3; ++e) {
      edgeSums[edgeKey(v[e], v[(e + 1) % 3])] += mFaceNormals[t];
    }
  }
  for (std::size_t t = 0; t < triangleCount; ++t) {
    for (int e = 0; e < 3; ++e) {
      mEdgeNormals[3 * t + static_cast<std::size_t>(e)] =
          edgeSums[edgeKey(mTriangles[3 * t + static_cast<std::size_t>(e)],
                           mTriangles[3 * t + static_cast<std::size_t>((e + 1) % 3)])];
    }
  }

  mTriangleSpheres.resize(triangleCount);
  for (std::size_t t = 0; t < triangleCount; ++t) {
    const glm::vec3 a = mPositions[mTriangles[3 * t]];
    const glm::vec3 b = mPositions[mTriangles[3 * t + 1]];
    const glm::vec3 c = mPositions[mTriangles[3 * t + 2]];
    const glm::vec3 centroid = (a + b + c) / 3.0f;
    const float radius =
        std::sqrt(std::max({glm::dot(a - centroid, a - centroid), glm::dot(b - centroid, b - centroid),
                            glm::dot(c - centroid, c - centroid)}));
    mTriangleSpheres[t] = glm::vec4(centroid, radius);
  }

  // Grid box: the mesh bounds padded so that the field is exact a little way outside the head
  // (the scalp patch and hair live there), extended with the cube-shaped cells.
  Bounds meshBounds;
  meshBounds.min = glm::vec3(std::numeric_limits<float>::max());
  meshBounds.max = glm::vec3(std::numeric_limits<float>::lowest());
  for (const std::uint32_t i : mTriangles) {
    meshBounds.min = glm::min(meshBounds.min, mPositions[i]);
    meshBounds.max = glm::max(meshBounds.max, mPositions[i]);
  }
  if (mTriangles.empty()) {
    meshBounds.min = meshBounds.max = glm::vec3(0.0f);
  }
  const glm::vec3 extent = meshBounds.extent();
  const float longest = std::max({extent.x, extent.y, extent.z, 1e-6f});
  const int cells = std::max(cellsAlongLongestAxis, 4);
  const float pad = 0.08f * longest;
  mCell = (longest + 2.0f * pad) / static_cast<float>(cells);
  for (int axis = 0; axis < 3; ++axis) {
    mCells[axis] = std::max(2, static_cast<int>(std::ceil((extent[axis] + 2.0f * pad) / mCell)));
  }
  const glm::vec3 gridExtent = glm::vec3(mCells) * mCell;
  mGridBounds.min = meshBounds.center() - 0.5f * gridExtent;
  mGridBounds.max = meshBounds.center() + 0.5f * gridExtent;

  // Bucket grid of triangles, one distance cell per bucket: short lists, and the tight box of each
  // bucket's triangles lets the search skip most of the buckets it passes.
  mBucketSize = mCell;
  mBucketOrigin = mGridBounds.min;
  mBuckets = glm::max(glm::ivec3(1), glm::ivec3(glm::ceil(gridExtent / mBucketSize)));
  const auto bucketOf = [&](glm::vec3 p) {
    return glm::clamp(glm::ivec3(glm::floor((p - mBucketOrigin) / mBucketSize)), glm::ivec3(0), mBuckets - 1);
  };
  const auto bucketIndex = [&](glm::ivec3 b) {
    return static_cast<std::size_t>((b.z * mBuckets.y + b.y) * mBuckets.x + b.x);
  };
  const std::size_t bucketCount = static_cast<std::size_t>(mBuckets.x) * static_cast<std::size_t>(mBuckets.y) *
                                  static_cast<std::size_t>(mBuckets.z);
  mBucketStart.assign(bucketCount + 1, 0);
  for (int pass = 0; pass < 2; ++pass) { // count, then fill
    std::vector<std::uint32_t> cursor;
    if (pass == 1) {
      for (std::size_t b = 0; b < bucketCount; ++b) {
        mBucketStart[b + 1] += mBucketStart[b];
      }
      mBucketTriangles.resize(mBucketStart[bucketCount]);
      cursor.assign(mBucketStart.begin(), mBucketStart.end() - 1);
      mBucketBoxes.assign(bucketCount, Bounds{glm::vec3(std::numeric_limits<float>::max()),
                                              glm::vec3(std::numeric_limits<float>::lowest())});
    }
    for (std::size_t t = 0; t < triangleCount; ++t) {
      const glm::vec3 a = mPositions[mTriangles[3 * t]];
      const glm::vec3 b = mPositions[mTriangles[3 * t + 1]];
      const glm::vec3 c = mPositions[mTriangles[3 * t + 2]];
      const glm::ivec3 lo = bucketOf(glm::min(a, glm::min(b, c)));
      const glm::ivec3 hi = bucketOf(glm::max(a, glm::max(b, c)));
      for (int z = lo.z; z <= hi.z; ++z) {
        for (int y = lo.y; y <= hi.y; ++y) {
          for (int x = lo.x; x <= hi.x; ++x) {
            const std::size_t bucket = bucketIndex({x, y, z});
            if (pass == 0) {
              ++mBucketStart[bucket + 1];
            } else {
              mBucketTriangles[cursor[bucket]++] = static_cast<std::uint32_t>(t);
              // The box of the triangle's part in this bucket: the triangle's box clipped to the
              // bucket, so that a large triangle does not make every bucket it spans look near.
              const glm::vec3 cellMin = mBucketOrigin + glm::vec3(x, y, z) * mBucketSize;
              Bounds& box = mBucketBoxes[bucket];
              box.min = glm::min(box.min, glm::max(glm::min(a, glm::min(b, c)), cellMin));
              box.max = glm::max(box.max, glm::min(glm::max(a, glm::max(b, c)), cellMin + mBucketSize));
            }
          }
        }
      }
    }
  }

  mBlocks = (mBuckets + kBlock - 1) / kBlock;
  mBlockBoxes.assign(static_cast<std::size_t>(mBlocks.x) * static_cast<std::size_t>(mBlocks.y) *
                         static_cast<std::size_t>(mBlocks.z),
                     Bounds{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())});
  for (int z = 0; z < mBuckets.z; ++z) {
    for (int y = 0; y < mBuckets.y; ++y) {
      for (int x = 0; x < mBuckets.x; ++x) {
        const Bounds& box = mBucketBoxes[bucketIndex({x, y, z})];
        const glm::ivec3 b = glm::ivec3(x, y, z) / kBlock;
        Bounds& blockBox = mBlockBoxes[static_cast<std::size_t>((b.z * mBlocks.y + b.y) * mBlocks.x + b.x)];
        blockBox.min = glm::min(blockBox.min, box.min);
        blockBox.max = glm::max(blockBox.max, box.max);
      }
    }
  }

  // Exact signed distances in a band around the surface, where the field is used (the scalp
  // patch, roots, collisions), slabs of z shared out between threads. An exact search costs in
  // proportion to the distance (every triangle near the sphere of that radius is a candidate), so
  // farther nodes instead inherit their neighbours' closest surface point (vector distance
  // propagation, Danielsson): nearly exact, and a small fraction of the cost.
  const glm::ivec3 nodes = mCells + 1;
  const std::size_t nodeCount =
      static_cast<std::size_t>(nodes.x) * static_cast<std::size_t>(nodes.y) * static_cast<std::size_t>(nodes.z);
  const float band = kExactBandCells * mCell;
  std::vector<glm::vec3> closest(nodeCount, glm::vec3(0.0f));
  std::vector<float> sign(nodeCount, 0.0f); // 0: no surface point known yet
  std::vector<char> exact(nodeCount, 0);
  const auto nodePosition = [&](int x, int y, int z) { return mGridBounds.min + glm::vec3(x, y, z) * mCell; };
  const unsigned threadCount = std::clamp(std::thread::hardware_concurrency(), 1u, 16u);
  const auto work = [&](unsigned worker) {
    std::uint32_t hint = 0; // the previous node's nearest triangle: usually close to this one's
    SearchScratch scratch;
    for (int z = static_cast<int>(worker); z < nodes.z; z += static_cast<int>(threadCount)) {
      for (int y = 0; y < nodes.y; ++y) {
        for (int x = 0; x < nodes.x; ++x) {
          const std::size_t i = static_cast<std::size_t>((z * nodes.y + y) * nodes.x + x);
          if (const auto n = nearest(nodePosition(x, y, z), band, hint, scratch)) {
            closest[i] = n->point;
            sign[i] = n->signedDistance < 0.0f ? -1.0f : 1.0f;
            exact[i] = 1;
          }
        }
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned worker = 1; worker < threadCount; ++worker) {
    threads.emplace_back(work, worker);
  }
  work(0);
  for (std::thread& thread : threads) {
    thread.join();
  }

  // Propagation: raster sweeps forward and backward over the 26-neighbourhood, twice; each node
  // outside the band takes whichever neighbour's closest point is nearest to it, with its sign
  // (the band separates inside from outside, so the sign carries over unchanged).
  for (int repeat = 0; repeat < 2; ++repeat) {
    for (int direction = 0; direction < 2; ++direction) {
      const int step = direction == 0 ? 1 : -1;
      const int z0 = direction == 0 ? 0 : nodes.z - 1;
      const int y0 = direction == 0 ? 0 : nodes.y - 1;
      const int x0 = direction == 0 ? 0 : nodes.x - 1;
      for (int z = z0; z >= 0 && z < nodes.z; z += step) {
        for (int y = y0; y >= 0 && y < nodes.y; y += step) {
          for (int x = x0; x >= 0 && x < nodes.x; x += step) {
            const std::size_t i = static_cast<std::size_t>((z * nodes.y + y) * nodes.x + x);
            if (exact[i]) {
              continue;
            }
            const glm::vec3 p = nodePosition(x, y, z);
            float best2 = sign[i] != 0.0f ? glm::dot(p - closest[i], p - closest[i]) : std::numeric_limits<float>::max();
            for (int dz = -1; dz <= 1; ++dz) {
              for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                  const int nx = x + dx;
                  const int ny = y + dy;
                  const int nz = z + dz;
                  if (nx < 0 || ny < 0 || nz < 0 || nx >= nodes.x || ny >= nodes.y || nz >= nodes.z) {
                    continue;
                  }
                  const std::size_t j = static_cast<std::size_t>((nz * nodes.y + ny) * nodes.x + nx);
                  if (sign[j] == 0.0f) {
                    continue;
                  }
                  const float d2 = glm::dot(p - closest[j], p - closest[j]);
                  if (d2 < best2) {
                    best2 = d2;
                    closest[i] = closest[j];
                    sign[i] = sign[j];
                  }
                }
              }
            }
          }
        }
      }
    }
  }
  mValues.resize(nodeCount);
  for (int z = 0; z < nodes.z; ++z) {
    for (int y = 0; y < nodes.y; ++y) {
      for (int x = 0; x < nodes.x; ++x) {
        const std::size_t i = static_cast<std::size_t>((z * nodes.y + y) * nodes.x + x);
        mValues[i] = sign[i] == 0.0f ? band : sign[i] * glm::length(nodePosition(x, y, z) - closest[i]);
      }
    }
  }
}

float MeshDistanceGrid::exactDistance(glm::vec3 p) const {
  std::uint32_t hint = 0;
  SearchScratch scratch;
  const auto n = nearest(p, std::numeric_limits<float>::infinity(), hint, scratch);
  return n ? n->signedDistance : std::numeric_limits<float>::max();
}

std::optional<MeshDistanceGrid::Nearest> MeshDistanceGrid::nearest(glm::vec3 p, float maxDistance, std::uint32_t& hint,
                                                                  SearchScratch& scratch) const {
  if (mTriangles.empty()) {
    return std::nullopt;
  }
  const auto triangleDistance2 = [&](std::uint32_t t, Closest& closest) {
    closest = closestOnTriangle(p, mPositions[mTriangles[3 * t]], mPositions[mTriangles[3 * t + 1]],
                                mPositions[mTriangles[3 * t + 2]]);
    const glm::vec3 d = p - closest.point;
    return glm::dot(d, d);
  };
  const auto boxDistance2 = [&](const Bounds& box) {
    const glm::vec3 d = glm::max(glm::max(box.min - p, p - box.max), glm::vec3(0.0f));
    return glm::dot(d, d);
  };

  scratch.stamp.resize(mTriangles.size() / 3, 0);
  if (++scratch.query == 0) { // wrapped: stale stamps could match again
    std::fill(scratch.stamp.begin(), scratch.stamp.end(), 0u);
    scratch.query = 1;
  }
  std::uint32_t bestTriangle = std::min(hint, static_cast<std::uint32_t>(mTriangles.size() / 3 - 1));
  Closest bestClosest{p, Region::Face};
  float best2 = triangleDistance2(bestTriangle, bestClosest);
  bool found = true;
  if (!(best2 < maxDistance * maxDistance)) {
    best2 = maxDistance * maxDistance; // nothing yet: only triangles within maxDistance count
    found = false;
  }

  // Best-first branch and bound over two levels of boxes: the blocks (kBlock^3 buckets) that
  // could hold something nearer than the hint's triangle, nearest box first, then their buckets,
  // then the triangles by bounding sphere. Opening the nearest boxes first makes the
  // bound tight early, so that even a node deep inside a bust tests only a few dozen triangles.
  const float blockSize = mBucketSize * static_cast<float>(kBlock);
  const float bound = std::sqrt(best2);
  const glm::ivec3 lo = glm::clamp(glm::ivec3(glm::floor((p - bound - mBucketOrigin) / blockSize)), glm::ivec3(0),
                                   mBlocks - 1);
  const glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((p + bound - mBucketOrigin) / blockSize)), glm::ivec3(0),
                                   mBlocks - 1);
  const glm::ivec3 bucketLo =
      glm::clamp(glm::ivec3(glm::floor((p - bound - mBucketOrigin) / mBucketSize)), glm::ivec3(0), mBuckets - 1);
  const glm::ivec3 bucketHi =
      glm::clamp(glm::ivec3(glm::floor((p + bound - mBucketOrigin) / mBucketSize)), glm::ivec3(0), mBuckets - 1);
  std::vector<std::pair<float, std::size_t>>& blocks = scratch.blocks;
  blocks.clear();
  for (int z = lo.z; z <= hi.z; ++z) {
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x) {
        const std::size_t block = static_cast<std::size_t>((z * mBlocks.y + y) * mBlocks.x + x);
        const float d2 = boxDistance2(mBlockBoxes[block]);
        if (d2 < best2) {
          blocks.emplace_back(d2, block);
        }
      }
    }
  }
  std::sort(blocks.begin(), blocks.end());
  std::vector<std::pair<float, std::size_t>>& buckets = scratch.buckets;
  for (const auto& [blockDistance2, block] : blocks) {
    if (blockDistance2 >= best2) {
      break;
    }
    const int bx0 = static_cast<int>(block % static_cast<std::size_t>(mBlocks.x));
    const int by0 = static_cast<int>((block / static_cast<std::size_t>(mBlocks.x)) % static_cast<std::size_t>(mBlocks.y));
    const int bz0 = static_cast<int>(block / static_cast<std::size_t>(mBlocks.x * mBlocks.y));
    // This block's buckets, less those beyond the search bound.
    const glm::ivec3 first = glm::max(glm::ivec3(bx0, by0, bz0) * kBlock, bucketLo);
    const glm::ivec3 last = glm::min(glm::min(glm::ivec3(bx0, by0, bz0) * kBlock + kBlock, mBuckets) - 1, bucketHi);
    buckets.clear();
    for (int bz = first.z; bz <= last.z; ++bz) {
      for (int by = first.y; by <= last.y; ++by) {
        for (int bx = first.x; bx <= last.x; ++bx) {
          const std::size_t bucket = static_cast<std::size_t>((bz * mBuckets.y + by) * mBuckets.x + bx);
          if (mBucketStart[bucket] == mBucketStart[bucket + 1]) {
            continue;
          }
          const float d2 = boxDistance2(mBucketBoxes[bucket]);
          if (d2 < best2) {
            buckets.emplace_back(d2, bucket);
          }
        }
      }
    }
    // Buckets are not sorted (a block holds few that pass, and sorting cost more than it saved).
    for (const auto& [bucketDistance2, bucket] : buckets) {
      if (bucketDistance2 >= best2) {
        continue;
      }
      for (std::uint32_t k = mBucketStart[bucket]; k < mBucketStart[bucket + 1]; ++k) {
        const std::uint32_t t = mBucketTriangles[k];
        if (scratch.stamp[t] == scratch.query) {
          continue; // already tested from another bucket it overlaps
        }
        scratch.stamp[t] = scratch.query;
        // Bounding sphere first: a few flops that spare most closest-point tests.
        const glm::vec4& sphere = mTriangleSpheres[t];
        const float gap = std::max(glm::length(p - glm::vec3(sphere)) - sphere.w, 0.0f);
        if (gap * gap >= best2) {
          continue;
        }
        Closest c;
        const float d2 = triangleDistance2(t, c);
        if (d2 < best2) {
          best2 = d2;
          bestTriangle = t;
          bestClosest = c;
          found = true;
        }
      }
    }
  }
  if (!found) {
    return std::nullopt;
  }
  hint = bestTriangle;

  const std::size_t t = bestTriangle;
  glm::vec3 pseudonormal = mFaceNormals[t];
  switch (bestClosest.region) {
  case Region::Face: break;
  case Region::VertexA: pseudonormal = mVertexNormals[mTriangles[3 * t]]; break;
  case Region::VertexB: pseudonormal = mVertexNormals[mTriangles[3 * t + 1]]; break;
  case Region::VertexC: pseudonormal = mVertexNormals[mTriangles[3 * t + 2]]; break;
  case Region::EdgeAB: pseudonormal = mEdgeNormals[3 * t]; break;
  case Region::EdgeBC: pseudonormal = mEdgeNormals[3 * t + 1]; break;
  case Region::EdgeCA: pseudonormal = mEdgeNormals[3 * t + 2]; break;
  }
  const float distance = std::sqrt(best2);
  return Nearest{glm::dot(p - bestClosest.point, pseudonormal) < 0.0f ? -distance : distance, bestClosest.point};
}

float MeshDistanceGrid::sample(glm::vec3 p) const {
  const glm::vec3 inside = glm::clamp(p, mGridBounds.min, mGridBounds.max);
  const float beyond = glm::length(p - inside);
  const glm::vec3 g = (inside - mGridBounds.min) / mCell;
  const glm::ivec3 i0 = glm::clamp(glm::ivec3(glm::floor(g)), glm::ivec3(0), mCells - 1);
  const glm::vec3 f = glm::clamp(g - glm::vec3(i0), glm::vec3(0.0f), glm::vec3(1.0f));
  const glm::ivec3 nodes = mCells + 1;
  const auto at = [&](int x, int y, int z) {
    return mValues[static_cast<std::size_t>(((i0.z + z) * nodes.y + (i0.y + y)) * nodes.x + (i0.x + x))];
  };
  const float c00 = glm::mix(at(0, 0, 0), at(1, 0, 0), f.x);
  const float c10 = glm::mix(at(0, 1, 0), at(1, 1, 0), f.x);
  const float c01 = glm::mix(at(0, 0, 1), at(1, 0, 1), f.x);
  const float c11 = glm::mix(at(0, 1, 1), at(1, 1, 1), f.x);
  return glm::mix(glm::mix(c00, c10, f.y), glm::mix(c01, c11, f.y), f.z) + beyond;
}

} // namespace hs::compute
