// A strand's seeded random streams: its width scale and the fuzziness offsets of its control
// points, from its wisp's seed. In key-frame playback (WispGpu.keyed) a wisp's seed and thickness
// jitter may differ between the two keys of a transition: both streams are drawn and blended by
// styleBlend, so each key draws exactly the strands it draws on its own. Needs hash.glsl and
// hair_shared.h.
#ifndef HAIRSKETCH_STRAND_STREAMS_GLSL
#define HAIRSKETCH_STRAND_STREAMS_GLSL

// The width scale of strand `index` of a wisp (compute/prepare/HairLayout.cpp's thicknessScale,
// the same arithmetic): the skeleton keeps the nominal width, imitators vary by up to +-jitter.
float strandWidthScale(uint seed, float jitter, uint index) {
  if (index == 0u) return 1.0;
  return 1.0 + jitter * (2.0 * unitFloat(pcgHash(seed * 0x85EBCA6Bu ^ pcgHash(index))) - 1.0);
}

float widthScaleOf(WispGpu wisp, StrandGpu strand) {
  if (wisp.keyed == 0u) return strand.thicknessScale;
  return mix(strandWidthScale(wisp.seed, wisp.jitterA, strand.imitatorIndex),
             strandWidthScale(wisp.seedB, wisp.jitterB, strand.imitatorIndex), wisp.styleBlend);
}

// The stream of fuzziness offsets of an imitator.
uint fuzzKey(uint seed, uint imitatorIndex) { return pcgHash(seed ^ pcgHash(imitatorIndex)); }

// Control point j's offset for fuzziness 1 and a unit sphere (§3.5, Fig. 5): uniform in the
// volume of the ball.
vec3 fuzzSample(uint key, uint j) {
  uint h1 = pcgHash(key ^ (j * 0x9E3779B9u));
  uint h2 = pcgHash(h1);
  uint h3 = pcgHash(h2);
  float z = 1.0 - 2.0 * unitFloat(h1);
  float phi = 6.28318530718 * unitFloat(h2);
  float ring = sqrt(max(0.0, 1.0 - z * z));
  vec3 direction = vec3(ring * cos(phi), ring * sin(phi), z);
  return pow(unitFloat(h3), 1.0 / 3.0) * direction;
}

// The offset of control point j of imitator `imitatorIndex` for fuzziness 1, of both keys' streams
// when the wisp is keyed and its seed changes between them.
vec3 fuzzOffsetOf(WispGpu wisp, uint imitatorIndex, uint j) {
  vec3 a = fuzzSample(fuzzKey(wisp.seed, imitatorIndex), j);
  if (wisp.keyed == 0u || wisp.seedB == wisp.seed) return a;
  return mix(a, fuzzSample(fuzzKey(wisp.seedB, imitatorIndex), j), wisp.styleBlend);
}

#endif
