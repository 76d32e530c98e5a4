// Viscous air drag noise of §4.2.4, restated line for line from compute/prepare/DragNoise.cpp (dragNoise,
// keyFade). Each axis is its own call (no per-invocation array indexed in a loop: LAVAPIPE.md).
#ifndef HAIRSKETCH_DRAG_NOISE_GLSL
#define HAIRSKETCH_DRAG_NOISE_GLSL

#include "hash.glsl"

const uint kDragNoiseWaves = 3u; // sinusoids per axis
const float kDragNoiseMinHz = 0.5;
const float kDragNoiseMaxHz = 2.0;
const float kDragNoisePi = 3.14159265358979323846;
const float kDragNoiseTwoPi = 2.0 * kDragNoisePi;

// x - floor(x), written out as DragNoise.cpp does rather than trusting the builtin's rounding.
float dragNoiseFract(float x) { return x - floor(x); }

// The mean of the axis' sinusoids, before scaling by amplitude * along^2.
float dragNoiseAxis(uint stream, uint axis, float time) {
  float sum = 0.0;
  [[unroll]] for (uint wave = 0u; wave < kDragNoiseWaves; ++wave) {
    uint h = pcgHash(stream + axis * kDragNoiseWaves + wave);
    float hz = kDragNoiseMinHz + (kDragNoiseMaxHz - kDragNoiseMinHz) * unitFloat(h);
    float phase = unitFloat(pcgHash(h)); // in turns
    // Reduced to one turn before scaling by 2 pi, so long playback keeps its precision.
    sum += sin(kDragNoiseTwoPi * dragNoiseFract(hz * time + phase));
  }
  return sum / float(kDragNoiseWaves);
}

vec3 dragNoise(uint seed, uint wisp, float along, float time, float amplitude) {
  float a = clamp(along, 0.0, 1.0);
  float scale = amplitude * a * a;
  if (scale == 0.0) return vec3(0.0);
  uint stream = pcgHash(pcgHash(seed) ^ wisp);
  vec3 offset = vec3(dragNoiseAxis(stream, 0u, time), dragNoiseAxis(stream, 1u, time), dragNoiseAxis(stream, 2u, time));
  return offset * scale;
}

// sin(pi t), computed as sin(pi min(t, 1 - t)) so that t = 1 gives 0 exactly.
float keyFade(float t) {
  float c = clamp(t, 0.0, 1.0);
  return sin(kDragNoisePi * min(c, 1.0 - c));
}

#endif
