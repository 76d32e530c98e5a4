// A convex stand-in for a closed head, for leaving out what the head hides: an axis-aligned
// ellipsoid inside the mesh. A ray from an eye outside a closed surface reaches a point inside it
// only by crossing the surface inward, through a triangle facing the eye, so whatever the ellipsoid hides from such an eye, the drawn mesh hides
// too; and since the ellipsoid is convex, a segment both of whose ends it hides is hidden whole
// (the rays to the segment sweep a triangle from the eye, and the ellipsoid's cut through that
// triangle, which both end rays cross, is convex). The line strips use it (LineDetail.h).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "Mesh.h"

namespace hs::compute {

struct Ellipsoid {
  glm::vec3 center{0.0f};
  glm::vec3 radii{0.0f}; // semi-axes along x, y and z
};

// Whether every edge of the mesh's triangles is run as often one way as the other: a surface with
// no boundary, consistently wound (an open neck, a hole or a triangle wound against its neighbours
// fails it). Edges shared by more than two triangles pass, as they may where a simplified mesh
// (Mesh::simplified) pinches: such a surface still bounds its inside, so a ray from outside to a
// point inside still crosses it inward before the point.
bool enclosesVolume(const Mesh& mesh);

// How far `shape`, centred at `center`, can be scaled and stay clear of every triangle: the
// distance from the centre to the nearest triangle in the space where `shape` is the unit ball.
// Stops early, with a value below `enough`, once the answer is known to be below `enough`.
float clearScale(const Mesh& mesh, glm::vec3 center, glm::vec3 shape, float enough = 0.0f);

// A large axis-aligned ellipsoid inside a closed mesh: centred, of the points of a grid over the
// bounds inside the mesh, at the one farthest from the surface, then grown one face of its
// bounding box at a time, each step keeping it clear of every triangle.
// nullopt for a mesh that does not enclose a volume, or wound inside out.
std::optional<Ellipsoid> inscribedEllipsoid(const Mesh& mesh);

} // namespace hs::compute
