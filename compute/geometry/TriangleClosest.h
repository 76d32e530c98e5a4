// The point of a triangle closest to a point (Ericson, Real-Time Collision Detection §5.1.5), with
// the part of the triangle it lies on: the distance grid signs a distance by that part's
// pseudonormal, the occluder fit (Occluder.h) keeps its ellipsoid clear of every triangle.
#pragma once

#include <glm/glm.hpp>

namespace hs::compute {

// Which part of a triangle is closest to a point.
enum class Region { Face, VertexA, VertexB, VertexC, EdgeAB, EdgeBC, EdgeCA };

struct Closest {
  glm::vec3 point;
  Region region;
};

// The point of triangle abc closest to p, and the Voronoi region it lies in.
Closest closestOnTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c);

} // namespace hs::compute
