// Plain C++ of the GSFS field kernel (force_field.comp) and of the lookup a mass makes
// (force_field.glsl, fieldForce()), written independently of the GLSL in the same order of
// operations, so the lockstep test compares them and only rounding differs.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "hair_shared.h"

namespace hs::compute::reference {

// One force per cell (xyz, w = 0), index (z * cellsY + y) * cellsX + x, at timeline `time`.
std::vector<glm::vec4> forceField(const gpu::GridGpu& grid, std::span<const gpu::ForceSegmentGpu> segments,
                                  float time, std::uint32_t falloffCells);

// The force of the cell containing p; zero outside the grid.
glm::vec3 fieldForce(const gpu::GridGpu& grid, std::span<const glm::vec4> forces, glm::vec3 p);

// The fading of one segment at `time`: 0 before it starts; a gust fades linearly to 0 over its
// duration; a steady wind (duration <= 0) stays at 1.
float forceTimeFactor(const gpu::ForceSegmentGpu& segment, float time);

} // namespace hs::compute::reference
