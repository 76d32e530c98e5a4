// Render points drawn as the picture needs them: a line strip per strand keeps, within each of the
// strand's control-point segments, every k-th of its render points (k a power of two dividing the
// segment's render points) for the largest k at which no point left out lies farther than
// `tolerance` pixels from the strip drawn through the kept ones. Straight runs and strands far
// from the eye are drawn with few segments, curls and close-ups with all of them, and the control
// points are always kept. line_indices.comp does this on the GPU every frame; this is its CPU twin.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "hair_shared.h"

namespace hs::app {

// The pixels a point left out may lie from the strip drawn instead (line_indices.comp's default).
inline constexpr float kLineTolerancePixels = 0.3f;
// The most render points a control-point segment has for the strip to leave some out.
inline constexpr std::uint32_t kLineDetailMaxSamples = 16;

// The render points of a control-point segment `samples` long (points `first` .. first + samples
// of `screen`, in pixels; a point behind the eye is NaN) that stay: every stride-th. A tolerance
// of 0 keeps every point.
std::uint32_t lineStride(std::span<const glm::vec2> screen, std::uint32_t first, std::uint32_t samples, float tolerance);

// The indices of one strand's strip: its kept render points (indices into the render points
// buffer), then restart indices up to renderPointCount + 1.
std::vector<std::uint32_t> lineStrip(const gpu::StrandGpu& strand, std::span<const glm::vec4> renderPoints,
                                     const glm::mat4& viewProjection, glm::vec2 viewport, float tolerance);

} // namespace hs::app
