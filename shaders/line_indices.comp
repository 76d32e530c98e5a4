#version 460
#extension GL_GOOGLE_include_directive : require
// The line strips of a batch as this frame's picture needs them (LineDetail.h has the rule and its
// CPU twin): one invocation per strand keeps, of its render points projected into the picture, the
// ends of chords that pass within push.tolerancePixels of every point they leave out. A strip takes
// a slot of renderPointCount + 1 indices, padded with restart indices, among the strips in layout
// order (a picture at full density: every strand) or among those in level order (below it: only
// the strands the level draws, a prefix of that order).
#include "render_bindings.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = kBindingRenderPointsIn) uniform samplerBuffer renderPoints;
layout(std430, set = 0, binding = kBindingRenderStrands) readonly buffer Strands { StrandGpu strands[]; };
layout(std430, set = 0, binding = kBindingLineLevelSlots) readonly buffer LevelSlots { uvec2 levelSlots[]; }; // strand, slot
layout(std430, set = 0, binding = kBindingLineIndices) writeonly buffer Indices { uint indices[]; };
layout(push_constant) uniform Push { LineIndicesPush push; };

const uint kRestart = 0xFFFFFFFFu;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

// Render point `index` in pixels (from the picture's centre), and whether it is in front of the eye.
vec2 screenOf(uint index, out bool ahead) {
  vec4 clip = camera.viewProjection * vec4(texelFetch(renderPoints, int(index)).xyz, 1.0);
  ahead = clip.w > 1e-4;
  return clip.xy / max(clip.w, 1e-4) * 0.5 * camera.viewport;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.strandCount) return;
  uint s = i;
  uint at = 0u;
  if (push.levelOrder != 0u) {
    uvec2 slot = levelSlots[i];
    s = slot.x;
    at = push.levelStart + slot.y;
  }
  StrandGpu strand = strands[s];
  uint first = strand.firstRenderPoint, n = strand.renderPointCount;
  if (push.levelOrder == 0u) at = first + s;
  uint written = 0u;
  if (n > 0u) indices[at + written++] = first;
  // From the last point kept (the anchor) a chord runs on while each next point's direction lies in
  // the sleeve: the directions [right, left] from the anchor that pass within the tolerance of
  // every point since. A point outside it, one coming back toward the anchor by more than the
  // tolerance, or one behind the eye ends the chord at the point before, the next anchor.
  const float tolerance = push.tolerancePixels;
  bool anchorAhead;
  vec2 anchor = screenOf(first, anchorAhead);
  uint anchorIndex = 0u;
  bool narrowed = false; // no point beyond the tolerance since the anchor: every direction
  vec2 left = vec2(0.0), right = vec2(0.0);
  float reach = 0.0; // the farthest a point since the anchor has come from it
  for (uint k = 1u; k < n; ++k) {
    bool ahead;
    vec2 p = screenOf(first + k, ahead);
    bool every = !(tolerance > 0.0) || !ahead || !anchorAhead;
    vec2 v = p - anchor;
    float d = length(v);
    vec2 dir = v / max(d, 1e-12);
    bool outside = narrowed && (cross2(right, dir) < 0.0 || cross2(dir, left) < 0.0);
    if ((every || outside || d < reach - tolerance) && anchorIndex + 1u != k) {
      anchorIndex = k - 1u;
      indices[at + written++] = first + anchorIndex;
      anchor = screenOf(first + anchorIndex, anchorAhead);
      v = p - anchor;
      d = length(v);
      dir = v / max(d, 1e-12);
      narrowed = false;
      reach = 0.0;
      every = !(tolerance > 0.0) || !ahead || !anchorAhead;
    }
    if (every) {
      anchorIndex = k;
      indices[at + written++] = first + k;
      anchor = p;
      anchorAhead = ahead;
      narrowed = false;
      reach = 0.0;
    } else if (d > tolerance) {
      // The directions within the tolerance of p: its own, turned either way by asin(tolerance / d).
      float sine = tolerance / d, cosine = sqrt(1.0 - sine * sine);
      vec2 l = vec2(dir.x * cosine - dir.y * sine, dir.x * sine + dir.y * cosine);
      vec2 r = vec2(dir.x * cosine + dir.y * sine, dir.y * cosine - dir.x * sine);
      left = narrowed && cross2(left, l) > 0.0 ? left : l;
      right = narrowed && cross2(r, right) > 0.0 ? right : r;
      narrowed = true;
      reach = max(reach, d);
    }
  }
  if (n > 1u && anchorIndex != n - 1u) indices[at + written++] = first + n - 1u;
  for (; written < n + 1u; ++written) indices[at + written] = kRestart;
}
