// Integer hashing for seeded randomness that is identical on every device and in the C++
// reference (compute/model/Hash.h): PCG output permutation of an LCG step.
#ifndef HAIRSKETCH_HASH_GLSL
#define HAIRSKETCH_HASH_GLSL

uint pcgHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// Uniform float in [0,1) from the top 24 bits.
float unitFloat(uint h) { return float(h >> 8u) * (1.0 / 16777216.0); }

#endif
