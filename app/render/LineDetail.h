// Render points drawn as the picture needs them: a line strip per strand keeps, of the strand's
// render points projected into the picture, the ends of chords that pass within `tolerance` pixels
// of every point they leave out. From each kept point (the anchor) a chord runs on while each next
// point's direction lies in the sleeve, the directions from the anchor that pass within the
// tolerance of every point since (Zhao and Saalfeld's sleeve-fitting simplification); a point
// outside it, one coming back toward the anchor by more than the tolerance, or one behind the eye
// ends the chord at the point before. Every point left out lies within the tolerance of its
// chord's line and at most the tolerance past its end. Straight runs and strands far from the eye
// are drawn with few segments, curls and close-ups with many. line_indices.comp does this on the
// GPU every frame; this is its CPU twin.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "hair_shared.h"

namespace hs::app {

// The pixels a point left out may lie from the strip drawn instead (line_indices.comp's default).
inline constexpr float kLineTolerancePixels = 0.5f;
// The strips' primitive restart index (line_indices.comp's kRestart).
inline constexpr std::uint32_t kRestartIndex = 0xFFFFFFFFu;

// Which of a strand's points (`screen`, in pixels; a point behind the eye is NaN) its strip keeps,
// as indices into `screen`: the first, the last and each chord's end. A tolerance of 0 keeps every
// point.
std::vector<std::uint32_t> keptLinePoints(std::span<const glm::vec2> screen, float tolerance);

// The indices of one strand's strip: its kept render points (indices into the render points
// buffer), then restart indices up to renderPointCount + 1.
std::vector<std::uint32_t> lineStrip(const gpu::StrandGpu& strand, std::span<const glm::vec4> renderPoints,
                                     const glm::mat4& viewProjection, glm::vec2 viewport, float tolerance);

} // namespace hs::app
