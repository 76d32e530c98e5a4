// Files made with other axes (z-up tools, scans): the rotation that takes a file's up axis to
// hairsketch's +y and its front (the way the face looks) to +z. Applied to head meshes and imported
// grooms alike, so the two stay together.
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

// The front assumed when a file gives only its up axis: +z for y-up, -y for z-up (the usual
// conventions of such tools), +z for x-up; negated with a negated up.
inline glm::vec3 defaultFront(glm::vec3 up) {
  if (up.y != 0.0f) return {0.0f, 0.0f, up.y};
  if (up.z != 0.0f) return {0.0f, -up.z, 0.0f};
  return {0.0f, 0.0f, 1.0f};
}

// p in a frame whose up and front are the given axes (perpendicular), turned by the proper rotation
// that takes up to +y and front to +z (and up x front to +x): z-up, -y front maps (x, y, z) to
// (x, z, -y).
inline glm::vec3 toSceneAxes(glm::vec3 p, glm::vec3 up, glm::vec3 front) {
  const glm::vec3 right = glm::cross(up, front);
  return {glm::dot(right, p), glm::dot(up, p), glm::dot(front, p)};
}

inline glm::vec3 toYUp(glm::vec3 p, glm::vec3 up) { return toSceneAxes(p, up, defaultFront(up)); }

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
