// The integer hash behind every seeded random choice (per-strand width, fuzziness), identical in
// C++ and GLSL (shaders/include/hash.glsl) so that a scene gives the same strands everywhere.
#pragma once

#include <cstdint>

namespace hs::compute {

constexpr std::uint32_t pcgHash(std::uint32_t v) {
  const std::uint32_t state = v * 747796405u + 2891336453u;
  const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

constexpr float unitFloat(std::uint32_t h) { return static_cast<float>(h >> 8u) * (1.0f / 16777216.0f); }

} // namespace hs::compute
