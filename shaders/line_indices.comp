#version 460
#extension GL_GOOGLE_include_directive : require
// The line strips of a batch as this frame's picture needs them (LineDetail.h has the rule and its
// CPU twin): one invocation per strand keeps, of its render points projected into the picture, the
// ends of chords that pass within push.tolerancePixels of every point they leave out, less the
// segments at either end that the head's stand-in hides (push.occluder*). A strip takes
// a slot of renderPointCount + 1 indices, padded with restart indices, among the strips in layout
// order (a picture at full density: every strand) or among those in level order (below it: only
// the strands the level draws, a prefix of that order).
#include "render_bindings.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = kBindingRenderPointsIn) uniform samplerBuffer renderPoints;
layout(std430, set = 0, binding = kBindingRenderStrands) readonly buffer Strands { StrandGpu strands[]; };
layout(std430, set = 0, binding = kBindingLineLevelSlots) readonly buffer LevelSlots { uvec2 levelSlots[]; }; // strand, slot
layout(std430, set = 0, binding = kBindingLineIndices) writeonly buffer Indices { uint indices[]; };
// Per strip, where the restart indices that pad its slot start, as the last rewrite left them: only
// the indices between the new end and the old are rewritten as restarts.
layout(std430, set = 0, binding = kBindingLineEnds) buffer Ends { uint ends[]; };
layout(push_constant) uniform Push { LineIndicesPush push; };

const uint kRestart = 0xFFFFFFFFu;

float cross2(vec2 a, vec2 b) { return a.x * b.y - a.y * b.x; }

vec3 pointAt(uint index) { return texelFetch(renderPoints, int(index)).xyz; }

// A render point in pixels (from the picture's centre), and whether it is in front of the eye.
vec2 screenOf(vec3 point, out bool ahead) {
  vec4 clip = camera.viewProjection * vec4(point, 1.0);
  ahead = clip.w > 1e-4;
  return clip.xy / max(clip.w, 1e-4) * 0.5 * camera.viewport;
}

// Whether the head's stand-in hides a render point (LineDetail.h's hiddenBy): the ray from the eye
// meets the unit ball and leaves it before the point.
bool hidden(vec3 point) {
  vec3 q = point * push.occluderScale.xyz + push.occluderOffset.xyz;
  vec3 e = push.occluderEye.xyz, d = q - e;
  float a = dot(d, d), b = dot(e, d), c = dot(e, e) - 1.0;
  float disc = b * b - a * c;
  return push.occluderScale.w != 0.0 && b < 0.0 && disc > 0.0 && sqrt(disc) - b < a;
}

// The strip's points as the walk keeps them: a segment hidden at both ends is left out while no
// segment has been drawn yet, and `drawnEnd` marks the end of the last one drawn, where the strip
// is cut when the walk ends.
struct Strip {
  uint at, written, drawnEnd;
  uint last;        // the kept point before
  bool lastHidden;
  bool started;     // a segment drawn
};

void keep(inout Strip strip, uint index, bool isHidden) {
  bool shown = !(strip.lastHidden && isHidden);
  if (!strip.started && shown) {
    indices[strip.at + strip.written++] = strip.last;
    strip.started = true;
  }
  if (strip.started) {
    indices[strip.at + strip.written++] = index;
    if (shown) strip.drawnEnd = strip.written;
  }
  strip.last = index;
  strip.lastHidden = isHidden;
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
  const vec3 root = pointAt(first);
  Strip strip = Strip(at, 0u, 0u, first, n > 0u && hidden(root), false);
  // From the last point kept (the anchor) a chord runs on while each next point's direction lies in
  // the sleeve: the directions [right, left] from the anchor that pass within the tolerance of
  // every point since. A point outside it, one coming back toward the anchor by more than the
  // tolerance, or one behind the eye ends the chord at the point before, the next anchor.
  const float tolerance = push.tolerancePixels;
  bool anchorAhead;
  vec2 anchor = screenOf(root, anchorAhead);
  uint anchorIndex = 0u;
  bool narrowed = false; // no point beyond the tolerance since the anchor: every direction
  vec2 left = vec2(0.0), right = vec2(0.0);
  float reach = 0.0; // the farthest a point since the anchor has come from it
  // Point k - 1: in pixels, in front of the eye, hidden.
  vec2 before = anchor;
  bool beforeAhead = anchorAhead, beforeHidden = strip.lastHidden;
  for (uint k = 1u; k < n; ++k) {
    const vec3 point = pointAt(first + k);
    bool ahead;
    vec2 p = screenOf(point, ahead);
    bool pHidden = hidden(point);
    bool every = !(tolerance > 0.0) || !ahead || !anchorAhead;
    vec2 v = p - anchor;
    float d = length(v);
    vec2 dir = v / max(d, 1e-12);
    bool outside = narrowed && (cross2(right, dir) < 0.0 || cross2(dir, left) < 0.0);
    if ((every || outside || d < reach - tolerance) && anchorIndex + 1u != k) {
      anchorIndex = k - 1u;
      keep(strip, first + anchorIndex, beforeHidden);
      anchor = before;
      anchorAhead = beforeAhead;
      v = p - anchor;
      d = length(v);
      dir = v / max(d, 1e-12);
      narrowed = false;
      reach = 0.0;
      every = !(tolerance > 0.0) || !ahead || !anchorAhead;
    }
    if (every) {
      anchorIndex = k;
      keep(strip, first + k, pHidden);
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
    before = p;
    beforeAhead = ahead;
    beforeHidden = pHidden;
  }
  if (n > 1u && anchorIndex != n - 1u) keep(strip, first + n - 1u, beforeHidden);
  // Past the last segment drawn: restarts, over what this walk wrote past it and what the last
  // rewrite left before its own end (beyond both, the slot already holds restarts).
  const uint endAt = push.endsStart + i;
  const uint stale = min(max(ends[endAt], strip.written), n + 1u);
  for (uint w = strip.drawnEnd; w < stale; ++w) indices[at + w] = kRestart;
  ends[endAt] = strip.drawnEnd;
}
