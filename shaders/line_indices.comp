#version 460
#extension GL_GOOGLE_include_directive : require
// The line strips of a batch as this frame's picture needs them (LineDetail.h has the rule and its
// CPU twin): one invocation per strand keeps, in each of its control-point segments, every k-th
// render point for the largest power of two k dividing the segment's render points at which no
// point left out lies farther than push.tolerancePixels from the strip through the kept ones. A
// strip takes a slot of renderPointCount + 1 indices, padded with restart indices, among the
// strips in layout order (a picture at full density: every strand) or among those in level order
// (below it: only the strands the level draws, a prefix of that order).
#include "render_bindings.glsl"

layout(local_size_x = 64) in;
layout(set = 0, binding = kBindingRenderPointsIn) uniform samplerBuffer renderPoints;
layout(std430, set = 0, binding = kBindingRenderStrands) readonly buffer Strands { StrandGpu strands[]; };
layout(std430, set = 0, binding = kBindingLineLevelSlots) readonly buffer LevelSlots { uvec2 levelSlots[]; }; // strand, slot
layout(std430, set = 0, binding = kBindingLineIndices) writeonly buffer Indices { uint indices[]; };
layout(push_constant) uniform Push { LineIndicesPush push; };

const uint kMaxSamples = 16u; // LineDetail.h's kLineDetailMaxSamples
const uint kRestart = 0xFFFFFFFFu;

float distanceToSegment(vec2 p, vec2 a, vec2 b) {
  vec2 d = b - a;
  float t = clamp(dot(p - a, d) / max(dot(d, d), 1e-12), 0.0, 1.0);
  return length(p - a - t * d);
}

// Render point `index` in pixels (from the picture's centre), and whether it is in front of the eye.
// Points are projected again where a test needs them rather than kept in a per-invocation array
// (../shared/LAVAPIPE.md: such an array indexed in a loop that is not unrolled miscompiles there).
vec2 screenOf(uint index, out bool ahead) {
  vec4 clip = camera.viewProjection * vec4(texelFetch(renderPoints, int(index)).xyz, 1.0);
  ahead = clip.w > 1e-4;
  return clip.xy / max(clip.w, 1e-4) * 0.5 * camera.viewport;
}

vec2 screenOf(uint index) {
  bool ahead;
  return screenOf(index, ahead);
}

// Every stride-th of the `samples` + 1 points from render point `first` stays.
uint strideOf(uint first, uint samples) {
  if (!(push.tolerancePixels > 0.0)) return 1u; // every render point
  bool ahead = true; // every point in front of the eye, or every point is kept
  for (uint j = 0u; j <= samples; ++j) {
    bool inFront;
    screenOf(first + j, inFront);
    ahead = ahead && inFront;
  }
  if (!ahead) return 1u;
  for (uint stride = samples; stride > 1u; stride /= 2u) {
    if (samples % stride != 0u) continue;
    bool close = true;
    for (uint j = 1u; j < samples; ++j) {
      if (j % stride == 0u) continue;
      uint a = j / stride * stride;
      close = close && distanceToSegment(screenOf(first + j), screenOf(first + a), screenOf(first + a + stride)) <=
                           push.tolerancePixels;
    }
    if (close) return stride;
  }
  return 1u;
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
  bool even = strand.pointCount > 1u && n > 1u && (n - 1u) % (strand.pointCount - 1u) == 0u;
  uint samples = even ? (n - 1u) / (strand.pointCount - 1u) : max(n, 2u) - 1u;
  bool fits = even && samples <= kMaxSamples;
  for (uint k = 0u; k + 1u < n; k += samples) {
    uint stride = fits ? strideOf(first + k, samples) : 1u;
    for (uint j = stride; j <= samples; j += stride) indices[at + written++] = first + k + j;
  }
  for (; written < n + 1u; ++written) indices[at + written] = kRestart;
}
