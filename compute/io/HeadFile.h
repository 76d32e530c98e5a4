// Head meshes from files: OBJ and PLY, each turned into a Head through makeMeshHead (Head.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "Head.h"

namespace hs::compute {

// A mesh as a PLY file gives it, before makeMeshHead turns it into a Head: positions in the file's
// units and axes, three position indices per triangle.
struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> triangles;
};

// What an OBJ file gives: positions and normals, and per triangle corner a position index and a
// normal index (-1 when the corner has none).
struct ObjMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> cornerPositions;
  std::vector<std::int64_t> cornerNormals;
};

// The readers behind loadObjHead and loadPlyHead, on a file's contents; `name` starts every
// message. They throw HeadError as the loaders do (a mesh with no faces included), never
// std::bad_alloc.
ObjMesh parseObjMesh(std::istream& in, const std::string& name);
MeshData parsePlyMesh(std::vector<char> bytes, const std::string& name);

// A head from a Wavefront OBJ file (v, vn, f with any of the v/vt/vn forms, polygons fanned into
// triangles). `scale` multiplies positions. The signed distance is sampled once into a grid.
// Throws HeadError naming the file and line for malformed input and for a mesh with no faces.
// `up` and `front` are the file's axes (UpAxis.h), turned to +y and +z; no front: defaultFront(up).
std::unique_ptr<Head> loadObjHead(const std::filesystem::path& path, float scale = 1.0f,
                                  glm::vec3 up = glm::vec3(0.0f, 1.0f, 0.0f),
                                  std::optional<glm::vec3> front = std::nullopt);

// A head from a PLY file: ASCII or binary little-endian, a "vertex" element with float or double
// x, y, z and a "face" element with a vertex_indices (or vertex_index) list; polygons are fanned
// into triangles and other elements and properties are skipped. Throws HeadError naming the file
// and the header line or byte offset and what was expected.
std::unique_ptr<Head> loadPlyHead(const std::filesystem::path& path, float scale = 1.0f,
                                  glm::vec3 up = glm::vec3(0.0f, 1.0f, 0.0f),
                                  std::optional<glm::vec3> front = std::nullopt);

} // namespace hs::compute
