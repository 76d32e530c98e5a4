// Render points drawn as the picture needs them: a line strip per strand keeps, of the strand's
// render points projected into the picture, the ends of chords that pass within `tolerance` pixels
// of every point they leave out. From each kept point (the anchor) a chord runs on while each next
// point's direction lies in the sleeve, the directions from the anchor that pass within the
// tolerance of every point since (Zhao and Saalfeld's sleeve-fitting simplification); a point
// outside it, one coming back toward the anchor by more than the tolerance, or one behind the eye
// ends the chord at the point before. Every point left out lies within the tolerance of its
// chord's line and at most the tolerance past its end. Straight runs and strands far from the eye
// are drawn with few segments, curls and close-ups with many. Segments the head hides are left
// out at a strip's ends: from the root up to the last segment before the first one the head's
// convex stand-in (compute::Ellipsoid) may not hide, and from past the last such one to the tip,
// so that a strand's hidden root and tip cost nothing and its strip still draws as one run (a
// hidden run between visible ones is drawn, for the depth test to hide). line_indices.comp
// does this on the GPU every frame; this is its CPU twin.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "Mesh.h"
#include "Occluder.h"
#include "hair_shared.h"

namespace hs::app {

// The pixels a point left out may lie from the strip drawn instead (line_indices.comp's default).
inline constexpr float kLineTolerancePixels = 0.5f;
// The strips' primitive restart index (line_indices.comp's kRestart).
inline constexpr std::uint32_t kRestartIndex = 0xFFFFFFFFu;

// The head's stand-in as one picture's strips leave out what it hides: the ellipsoid, inside the
// drawn mesh, shrunk so that a segment it hides is hidden with every pixel a line `linePixels`
// wide fills around it (half the width and a pixel and a half, twice over, at the ellipsoid's far
// side). A point p is in the unit ball's space at p * scale + offset, the eye at `eye`.
struct LineOccluder {
  glm::vec3 scale{0.0f};
  glm::vec3 offset{0.0f};
  glm::vec3 eye{0.0f};
  bool active = false; // false: hides nothing
};

// The occluder of a picture from `eye` (`focalPixels`: pixels a scene unit covers at unit depth).
// Hides nothing without an ellipsoid, from an eye within the head's `bounds` (a view from inside
// the head sees what the ellipsoid would hide), or where the shrinking leaves too little of it.
LineOccluder lineOccluder(const std::optional<compute::Ellipsoid>& ellipsoid, const compute::Bounds& bounds,
                          glm::vec3 eye, float focalPixels, float linePixels);

// Whether the occluder hides `p` from its eye: the ray from the eye meets it and leaves it before p.
bool hiddenBy(const LineOccluder& occluder, glm::vec3 p);

// Which of a strand's points (`screen`, in pixels; a point behind the eye is NaN) its strip keeps,
// as indices into `screen`: the first, the last and each chord's end. A tolerance of 0 keeps every
// point.
std::vector<std::uint32_t> keptLinePoints(std::span<const glm::vec2> screen, float tolerance);

// Of the kept points (keptLinePoints) and whether each point is hidden (`hidden`, indexed as
// `screen` was), those the strip draws: from the start of the first segment not hidden at both
// ends to the end of the last one; none when every segment is hidden.
std::vector<std::uint32_t> drawnLinePoints(std::span<const std::uint32_t> kept, const std::vector<bool>& hidden);

// The indices of one strand's strip: its drawn render points (indices into the render points
// buffer), then restart indices up to renderPointCount + 1.
std::vector<std::uint32_t> lineStrip(const gpu::StrandGpu& strand, std::span<const glm::vec4> renderPoints,
                                     const glm::mat4& viewProjection, glm::vec2 viewport, float tolerance,
                                     const LineOccluder& occluder = {});

} // namespace hs::app
