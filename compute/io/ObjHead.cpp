// A head read from a Wavefront OBJ file: a strict parser for the subset that matters (v, vn, f),
// whose errors name the file and line, plus a signed distance grid and an estimated skull frame so
// that any sculpted or scanned head can take the scalp patch.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <new>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "Head.h"
#include "HeadFile.h"
#include "MeshDistanceGrid.h"
#include "UpAxis.h"

namespace hs::compute {
namespace {

class ObjParser {
public:
  ObjParser(std::string fileName, std::istream& in) : mFileName(std::move(fileName)), mIn(in) {}

  ObjMesh parse() {
    std::string line;
    try {
      while (std::getline(mIn, line)) {
        ++mLine;
        parseLine(line);
      }
    } catch (const std::bad_alloc&) {
      fail("out of memory reading the OBJ mesh (" + std::to_string(mData.positions.size()) + " vertices, " +
           std::to_string(mData.cornerPositions.size() / 3) + " triangles so far)");
    }
    if (mData.cornerPositions.empty()) {
      throw HeadError(mFileName + ": no faces");
    }
    return std::move(mData);
  }

private:
  [[noreturn]] void fail(const std::string& what) const {
    throw HeadError(mFileName + ":" + std::to_string(mLine) + ": " + what);
  }

  static std::vector<std::string_view> split(std::string_view s) {
    std::vector<std::string_view> tokens;
    std::size_t i = 0;
    while (i < s.size()) {
      while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\f' || s[i] == '\v')) {
        ++i;
      }
      std::size_t j = i;
      while (j < s.size() && !(s[j] == ' ' || s[j] == '\t' || s[j] == '\r' || s[j] == '\f' || s[j] == '\v')) {
        ++j;
      }
      if (j > i) {
        tokens.push_back(s.substr(i, j - i));
      }
      i = j;
    }
    return tokens;
  }

  void parseLine(std::string_view line) {
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    const std::vector<std::string_view> tokens = split(line);
    if (tokens.empty()) {
      return;
    }
    const std::string_view keyword = tokens.front();
    if (keyword == "v") {
      mData.positions.push_back(parseVector(tokens, "v"));
    } else if (keyword == "vn") {
      mData.normals.push_back(parseVector(tokens, "vn"));
    } else if (keyword == "f") {
      parseFace(tokens);
    }
    // Everything else (vt, o, g, s, usemtl, mtllib, l, p, ...) says nothing about the surface.
  }

  float parseNumber(std::string_view token, const char* what) const {
    float value = 0.0f;
    const char* begin = token.data();
    const char* end = token.data() + token.size();
    if (begin != end && *begin == '+') {
      ++begin; // from_chars rejects a leading plus, which some exporters write
    }
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range) {
      fail(std::string("expected a finite ") + what + ", got '" + std::string(token) + "'");
    }
    if (ec != std::errc() || ptr != end) {
      fail(std::string("expected a number for the ") + what + ", got '" + std::string(token) + "'");
    }
    if (!std::isfinite(value)) {
      fail(std::string("expected a finite ") + what + ", got '" + std::string(token) + "'");
    }
    return value;
  }

  glm::vec3 parseVector(const std::vector<std::string_view>& tokens, const char* keyword) const {
    // Extra numbers (a w, or the vertex colours some exporters append) are allowed and ignored.
    if (tokens.size() < 4) {
      fail("expected 3 coordinates after '" + std::string(keyword) + "', got " + std::to_string(tokens.size() - 1));
    }
    static constexpr const char* kAxes[3] = {"x coordinate", "y coordinate", "z coordinate"};
    glm::vec3 v;
    for (int axis = 0; axis < 3; ++axis) {
      v[axis] = parseNumber(tokens[static_cast<std::size_t>(axis) + 1], kAxes[axis]);
    }
    for (std::size_t i = 4; i < tokens.size(); ++i) {
      parseNumber(tokens[i], "extra component");
    }
    return v;
  }

  // An OBJ index: 1-based, or negative counting back from the last element defined so far.
  std::int64_t parseIndex(std::string_view token, std::string_view corner, std::size_t count, const char* what) const {
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size() || value == 0) {
      fail(std::string("expected a nonzero integer ") + what + " index in '" + std::string(corner) + "', got '" +
           std::string(token) + "'");
    }
    const std::int64_t resolved = value > 0 ? value - 1 : static_cast<std::int64_t>(count) + value;
    if (resolved < 0 || resolved >= static_cast<std::int64_t>(count)) {
      fail(std::string(what) + " index " + std::to_string(value) + " out of range: expected 1.." + std::to_string(count) +
           " or -1..-" + std::to_string(count) + " (" + std::to_string(count) + " defined so far)");
    }
    return resolved;
  }

  void parseFace(const std::vector<std::string_view>& tokens) {
    const std::size_t cornerCount = tokens.size() - 1;
    if (cornerCount < 3) {
      fail("expected at least 3 vertices in a face, got " + std::to_string(cornerCount));
    }
    std::vector<std::uint32_t> positions;
    std::vector<std::int64_t> normals;
    for (std::size_t k = 1; k < tokens.size(); ++k) {
      const std::string_view corner = tokens[k];
      // v, v/vt, v//vn or v/vt/vn.
      const std::size_t slash1 = corner.find('/');
      const std::string_view vPart = corner.substr(0, slash1);
      std::string_view tPart;
      std::string_view nPart;
      if (slash1 != std::string_view::npos) {
        const std::string_view rest = corner.substr(slash1 + 1);
        const std::size_t slash2 = rest.find('/');
        tPart = rest.substr(0, slash2);
        if (slash2 != std::string_view::npos) {
          nPart = rest.substr(slash2 + 1);
          if (nPart.empty() || nPart.find('/') != std::string_view::npos) {
            fail("expected v, v/vt, v//vn or v/vt/vn, got '" + std::string(corner) + "'");
          }
        } else if (tPart.empty()) {
          fail("expected v, v/vt, v//vn or v/vt/vn, got '" + std::string(corner) + "'");
        }
      }
      positions.push_back(
          static_cast<std::uint32_t>(parseIndex(vPart, corner, mData.positions.size(), "vertex")));
      if (!tPart.empty()) {
        // Texture coordinates are not stored, but a bad reference is still a broken file.
        std::int64_t value = 0;
        const auto [ptr, ec] = std::from_chars(tPart.data(), tPart.data() + tPart.size(), value);
        if (ec != std::errc() || ptr != tPart.data() + tPart.size() || value == 0) {
          fail("expected a nonzero integer texture index in '" + std::string(corner) + "', got '" +
               std::string(tPart) + "'");
        }
      }
      normals.push_back(nPart.empty() ? -1 : parseIndex(nPart, corner, mData.normals.size(), "normal"));
    }
    // Fan the polygon: fine for the convex faces that exporters write.
    for (std::size_t k = 1; k + 1 < positions.size(); ++k) {
      for (const std::size_t corner : {std::size_t{0}, k, k + 1}) {
        mData.cornerPositions.push_back(positions[corner]);
        mData.cornerNormals.push_back(normals[corner]);
      }
    }
  }

  std::string mFileName;
  std::istream& mIn;
  std::size_t mLine = 0;
  ObjMesh mData;
};

class ObjHead final : public Head {
public:
  ObjHead(const std::string& fileName, ObjMesh data, float scale, glm::vec3 up, glm::vec3 front) {
    for (glm::vec3& p : data.positions) {
      p = toSceneAxes(p * scale, up, front);
    }
    for (glm::vec3& n : data.normals) {
      n = toSceneAxes(n, up, front);
    }
    // Only referenced vertices count (stray ones would skew the bounds and the skull estimate).
    std::vector<std::int64_t> compact(data.positions.size(), -1);
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> triangles;
    triangles.reserve(data.cornerPositions.size());
    for (const std::uint32_t i : data.cornerPositions) {
      if (compact[i] < 0) {
        compact[i] = static_cast<std::int64_t>(positions.size());
        positions.push_back(data.positions[i]);
      }
      triangles.push_back(static_cast<std::uint32_t>(compact[i]));
    }
    // The sign of the distance needs outward winding; a mesh wound the other way round (negative
    // enclosed volume) is flipped as a whole.
    double volume = 0.0;
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
      volume += static_cast<double>(
          glm::dot(positions[triangles[t]], glm::cross(positions[triangles[t + 1]], positions[triangles[t + 2]])));
    }
    const bool flip = volume < 0.0;
    if (flip) {
      for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
        std::swap(triangles[t + 1], triangles[t + 2]);
      }
    }

    buildDrawMesh(data, compact, positions, triangles, flip);
    mDistance = std::make_unique<MeshDistanceGrid>(positions, triangles);
    estimateSkull(positions);
    mDescription = fileName + " (" + std::to_string(positions.size()) + " vertices)";
  }

  float signedDistance(glm::vec3 p) const override { return mDistance->sample(p); }

  const MeshDistanceGrid& distanceGrid() const { return *mDistance; }

private:
  // The drawn mesh uses the file's normals when every corner has one (split where a position
  // carries several, so creases stay sharp), otherwise area-weighted normals.
  void buildDrawMesh(const ObjMesh& data, const std::vector<std::int64_t>& compact,
                     const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& triangles, bool flip) {
    const bool fileNormals =
        std::all_of(data.cornerNormals.begin(), data.cornerNormals.end(), [](std::int64_t n) { return n >= 0; });
    if (!fileNormals) {
      mMesh.positions = positions;
      mMesh.indices = triangles;
      mMesh.computeNormals();
      return;
    }
    std::unordered_map<std::uint64_t, std::uint32_t> vertexOf;
    for (std::size_t c = 0; c < data.cornerPositions.size(); ++c) {
      const auto p = static_cast<std::uint64_t>(compact[data.cornerPositions[c]]);
      const auto n = static_cast<std::uint64_t>(data.cornerNormals[c]);
      const std::uint64_t key = (p << 32) | n;
      auto [it, inserted] = vertexOf.try_emplace(key, static_cast<std::uint32_t>(mMesh.positions.size()));
      if (inserted) {
        mMesh.positions.push_back(positions[p]);
        glm::vec3 normal = data.normals[n];
        const float len = glm::length(normal);
        normal = len > 0.0f ? normal / len : glm::vec3(0.0f, 1.0f, 0.0f);
        mMesh.normals.push_back(normal); // as authored, even when the winding was flipped
      }
      mMesh.indices.push_back(it->second);
    }
    if (flip) {
      for (std::size_t t = 0; t + 2 < mMesh.indices.size(); t += 3) {
        std::swap(mMesh.indices[t + 1], mMesh.indices[t + 2]);
      }
    }
    (void)triangles;
  }

  // The file gives no skull, so assume the convention of the built-in head (y up, face toward +z,
  // which is how heads are usually exported) and take the cranium from the top of the mesh: the
  // vertices in the top 28% of the height are the crown and the upper head down to about the
  // ears, for a bust as for a bare head; their horizontal bounds give the centre and the radius.
  void estimateSkull(const std::vector<glm::vec3>& positions) {
    Bounds all;
    all.min = all.max = positions.front();
    for (const glm::vec3& p : positions) {
      all.min = glm::min(all.min, p);
      all.max = glm::max(all.max, p);
    }
    constexpr float kTopFraction = 0.28f;
    const float cut = all.max.y - kTopFraction * all.extent().y;
    Bounds top;
    top.min = glm::vec3(std::numeric_limits<float>::max());
    top.max = glm::vec3(std::numeric_limits<float>::lowest());
    for (const glm::vec3& p : positions) {
      if (p.y >= cut) {
        top.min = glm::min(top.min, p);
        top.max = glm::max(top.max, p);
      }
    }
    const glm::vec3 extent = top.extent();
    // Half the mean of width and depth: the depth includes the brow and maybe the nose, the width
    // maybe the ears, so the mean of the two is a fair cranium radius; never more than the slab
    // is tall, which would put the centre below it.
    const float radius = std::max(0.25f * (extent.x + extent.z), 1e-6f);
    mSkull.up = {0.0f, 1.0f, 0.0f};
    mSkull.front = {0.0f, 0.0f, 1.0f};
    mSkull.radius = radius;
    mSkull.center = {top.center().x, all.max.y - radius, top.center().z};
  }

  std::unique_ptr<MeshDistanceGrid> mDistance;
};

} // namespace

std::unique_ptr<Head> makeMeshHead(const std::string& fileName, std::vector<glm::vec3> positions,
                                   std::vector<std::uint32_t> triangles, float scale, glm::vec3 up,
                                   std::optional<glm::vec3> frontAxis) {
  const glm::vec3 front = frontAxis ? *frontAxis : defaultFront(up);
  if (!(scale > 0.0f) || !std::isfinite(scale)) {
    throw HeadError(fileName + ": expected a positive finite scale, got " + std::to_string(scale));
  }
  if (triangles.empty()) {
    throw HeadError(fileName + ": no faces");
  }
  if (triangles.size() % 3 != 0)
    throw HeadError(fileName + ": " + std::to_string(triangles.size()) + " triangle corners, not whole triangles");
  for (std::size_t c = 0; c < triangles.size(); ++c)
    if (triangles[c] >= positions.size())
      throw HeadError(fileName + ": triangle " + std::to_string(c / 3) + " names vertex " + std::to_string(triangles[c]) +
                      " of " + std::to_string(positions.size()));
  if (!isAxis(up) || !isAxis(front) || glm::dot(up, front) != 0.0f)
    throw HeadError(fileName + ": expected up and front axes (+-x, +-y or +-z), perpendicular");
  ObjMesh data;
  data.positions = std::move(positions);
  data.cornerPositions = std::move(triangles);
  data.cornerNormals.assign(data.cornerPositions.size(), -1);
  return std::make_unique<ObjHead>(fileName, std::move(data), scale, up, front);
}

ObjMesh parseObjMesh(std::istream& in, const std::string& name) { return ObjParser(name, in).parse(); }

std::unique_ptr<Head> loadObjHead(const std::filesystem::path& path, float scale, glm::vec3 up,
                                  std::optional<glm::vec3> frontAxis) {
  const glm::vec3 front = frontAxis ? *frontAxis : defaultFront(up);
  const std::string fileName = path.filename().string();
  if (!(scale > 0.0f) || !std::isfinite(scale)) {
    throw HeadError(fileName + ": expected a positive finite scale, got " + std::to_string(scale));
  }
  std::ifstream in(path);
  if (!in) {
    throw HeadError(path.string() + ": cannot open the head file (does it exist and is it readable?)");
  }
  if (!isAxis(up) || !isAxis(front) || glm::dot(up, front) != 0.0f)
    throw HeadError(fileName + ": expected up and front axes (+-x, +-y or +-z), perpendicular");
  ObjMesh data = parseObjMesh(in, path.string());
  return std::make_unique<ObjHead>(fileName, std::move(data), scale, up, front);
}

} // namespace hs::compute
