#include "Occluder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "TriangleClosest.h"

namespace hs::compute {
namespace {

// Centres tried across the bounds, per axis, before the search.
constexpr int kCentreGrid = 6;

// How many times the mesh winds around p, counted along a ray from it (a direction that lines up
// with no axis, so that the ray meets edges seldom): each triangle crossed outward +1, inward -1.
// 1 inside a mesh wound outward, 0 outside it.
int winding(const Mesh& mesh, glm::vec3 p) {
  const glm::vec3 dir = glm::normalize(glm::vec3(0.8631f, 0.3947f, 0.3149f));
  int turns = 0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    if (!mesh.rayTriangle(t, p, dir)) continue;
    const glm::vec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                    c = mesh.positions[mesh.indices[3 * t + 2]];
    turns += glm::dot(glm::cross(b - a, c - a), dir) > 0.0f ? 1 : -1;
  }
  return turns;
}

} // namespace

bool enclosesVolume(const Mesh& mesh) {
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) return false;
  // Each undirected edge, counted +1 when run from its lower vertex, -1 the other way.
  std::unordered_map<std::uint64_t, int> balance;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t from = mesh.indices[3 * t + static_cast<std::size_t>(e)];
      const std::uint32_t to = mesh.indices[3 * t + static_cast<std::size_t>((e + 1) % 3)];
      if (from == to) return false;
      const std::uint64_t key = (std::uint64_t{std::min(from, to)} << 32) | std::max(from, to);
      balance[key] += from < to ? 1 : -1;
    }
  return std::all_of(balance.begin(), balance.end(), [](const auto& edge) { return edge.second == 0; });
}

float clearScale(const Mesh& mesh, glm::vec3 center, glm::vec3 shape, float enough) {
  std::vector<glm::vec3> unit(mesh.positions.size());
  for (std::size_t i = 0; i < unit.size(); ++i) unit[i] = (mesh.positions[i] - center) / shape;
  float nearest = std::numeric_limits<float>::max();
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::vec3 closest = closestOnTriangle(glm::vec3(0.0f), unit[mesh.indices[3 * t]],
                                                unit[mesh.indices[3 * t + 1]], unit[mesh.indices[3 * t + 2]])
                                  .point;
    nearest = std::min(nearest, glm::length(closest));
    if (nearest < enough) return nearest;
  }
  return nearest;
}

std::optional<Ellipsoid> inscribedEllipsoid(const Mesh& mesh) {
  if (!enclosesVolume(mesh)) return std::nullopt;
  const Bounds bounds = mesh.bounds();
  // The start: the grid point inside the mesh farthest from its surface, as a ball.
  glm::vec3 center(0.0f);
  float radius = 0.0f;
  for (int i = 0; i < kCentreGrid; ++i)
    for (int j = 0; j < kCentreGrid; ++j)
      for (int k = 0; k < kCentreGrid; ++k) {
        const glm::vec3 at = bounds.min + bounds.extent() * (glm::vec3(i, j, k) + 0.5f) / float(kCentreGrid);
        const float clear = clearScale(mesh, at, glm::vec3(1.0f), radius);
        if (clear > radius && winding(mesh, at) == 1) {
          center = at;
          radius = clear;
        }
      }
  if (!(radius > 0.0f)) return std::nullopt;

  // Grown face by face: the ellipsoid is the one inscribed in a box, and a step moves one of the
  // box's six faces outward (the centre moves half the step with it) while the ellipsoid stays
  // clear of every triangle; the step halves when no face can move. A centre moves by at most an
  // eighth of the start's radius, less than any semi-axis, so it lies inside the ellipsoid before,
  // inside the mesh; and an ellipsoid clear of every triangle around a centre inside the mesh lies
  // inside it whole. The ball, found touching the surface, starts a little smaller, so that its
  // faces can move.
  glm::vec3 lo = center - 0.9f * radius, hi = center + 0.9f * radius;
  const auto clear = [&](glm::vec3 l, glm::vec3 h) {
    return clearScale(mesh, 0.5f * (l + h), 0.5f * (h - l), 1.0f) >= 1.0f;
  };
  for (float step = 0.25f * radius; step > 1e-3f * radius; step *= 0.5f) {
    for (bool moved = true; moved;) {
      moved = false;
      for (int face = 0; face < 6; ++face) {
        glm::vec3 l = lo, h = hi;
        if (face < 3)
          l[face] -= step;
        else
          h[face - 3] += step;
        if (!clear(l, h)) continue;
        lo = l;
        hi = h;
        moved = true;
      }
    }
  }
  center = 0.5f * (lo + hi);
  const glm::vec3 radii = 0.5f * (hi - lo);
  // A little inside what was found clear, for the rounding of the distances.
  return Ellipsoid{center, 0.999f * radii * std::min(1.0f, clearScale(mesh, center, radii))};
}

} // namespace hs::compute
