// Files made with another up axis (z-up tools, scans): the rotation that takes a file's up axis to
// hairsketch's +y. Applied to head meshes and imported grooms alike, so the two stay together.
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace hs::compute {

// The six axes a file's up can be: +x, -x, +y, -y, +z, -z (as unit vectors).
inline bool isAxis(glm::vec3 up) {
  int ones = 0, zeros = 0;
  for (int i = 0; i < 3; ++i) {
    ones += (up[i] == 1.0f || up[i] == -1.0f) ? 1 : 0;
    zeros += up[i] == 0.0f ? 1 : 0;
  }
  return ones == 1 && zeros == 2;
}

// p in a frame whose up is `up` (an axis), turned by a proper rotation so that `up` becomes +y:
// z-up (0,0,1) maps (x, y, z) to (x, z, -y), so a z-up file's front (-y) becomes +z.
inline glm::vec3 toYUp(glm::vec3 p, glm::vec3 up) {
  if (up.y == 1.0f) return p;
  if (up.y == -1.0f) return {p.x, -p.y, -p.z};
  if (up.z == 1.0f) return {p.x, p.z, -p.y};
  if (up.z == -1.0f) return {p.x, -p.z, p.y};
  if (up.x == 1.0f) return {-p.y, p.x, p.z};
  return {p.y, -p.x, p.z}; // -x
}

// "y", "+y", "-z", ... -> the axis; nothing for anything else.
inline std::optional<glm::vec3> parseAxis(const std::string& text) {
  std::string t = text;
  float sign = 1.0f;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1.0f : 1.0f;
    t = t.substr(1);
  }
  if (t == "x") return glm::vec3(sign, 0.0f, 0.0f);
  if (t == "y") return glm::vec3(0.0f, sign, 0.0f);
  if (t == "z") return glm::vec3(0.0f, 0.0f, sign);
  return std::nullopt;
}

} // namespace hs::compute
