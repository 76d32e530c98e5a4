// A head the hair grows on: a surface mesh for drawing and ray casts, a signed distance for
// "is this point inside the head", and the frame the scalp patch is fitted in.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "Mesh.h"
#include "MeshBvh.h"

namespace hs::compute {

// Thrown for a head file that cannot be used; the message names the file, the line and what was
// expected ("head.obj:12: expected 3 vertex indices per face, got 2").
class HeadError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Where the skull is, for fitting the scalp patch: its centre, the up direction (crown) and the
// front direction (face), and a typical radius. Scene units.
struct SkullFrame {
  glm::vec3 center{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  glm::vec3 front{0.0f, 0.0f, 1.0f};
  float radius = 0.1f;
};

class Head {
public:
  virtual ~Head() = default;
  Head() = default;
  Head(const Head&) = delete;
  Head& operator=(const Head&) = delete;

  // Negative inside the head, positive outside, in scene units (exact or a close approximation).
  virtual float signedDistance(glm::vec3 p) const = 0;
  // Outward unit direction of increasing distance at p (central differences by default).
  virtual glm::vec3 gradient(glm::vec3 p) const;

  const Mesh& mesh() const { return mMesh; }
  // Nearest hit of a ray with the mesh: mesh().raycast's hit, through a MeshBvh built on the first
  // cast (from any thread).
  std::optional<RayHit> raycast(glm::vec3 origin, glm::vec3 direction) const;
  const SkullFrame& skull() const { return mSkull; }
  // Short human-readable description ("built-in head", "head.obj (8394 vertices)").
  const std::string& description() const { return mDescription; }

  // Moves p out along the gradient until it is at least `margin` outside the surface.
  glm::vec3 pushOutside(glm::vec3 p, float margin) const;

protected:
  Mesh mMesh;
  SkullFrame mSkull;
  std::string mDescription;

private:
  mutable std::once_flag mBvhBuilt;
  mutable std::unique_ptr<MeshBvh> mBvh;
};

// The built-in procedural head: cranium, brow, eye sockets, nose, cheeks, jaw and chin, ears and
// neck, as a smooth signed distance field, meshed once. Metres; y up, face toward +z, about 0.24 m
// from chin to crown.
std::unique_ptr<Head> makeProceduralHead();

// A head from triangles already read (three indices into `positions` per triangle), as the mesh
// loaders build it: positions scaled, winding made outward, distance grid, skull estimated from the
// top of the mesh. `fileName` names the head in descriptions and errors; a corner naming a vertex
// past `positions` is refused (HeadError).
std::unique_ptr<Head> makeMeshHead(const std::string& fileName, std::vector<glm::vec3> positions,
                                   std::vector<std::uint32_t> triangles, float scale,
                                   glm::vec3 up = glm::vec3(0.0f, 1.0f, 0.0f),
                                   std::optional<glm::vec3> front = std::nullopt);

} // namespace hs::compute
