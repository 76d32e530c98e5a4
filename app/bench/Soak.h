// `hairsketch soak`: the demo hairstyle simulated for a long time under random gusts and winds that
// change direction, with its invariants checked as it goes: every value finite, the masses and the
// formed strands at their rest lengths, no render point inside the render margin, the roots fixed
// and the process's resident memory flat. Prints what it measured; non-zero exit on a violation.
#pragma once

#include <cstdint>
#include <string>

namespace hs::app {

struct DeviceOptions;

struct SoakOptions {
  std::uint64_t subSteps = 100000; // physics sub-steps per mode
  std::uint32_t subStepsPerFrame = 16;
  std::uint32_t checkEvery = 25;   // frames between checks (each reads the hair back)
  std::string modes = "both";      // "skeleton", "full" (every strand simulated) or "both"
  // Strands of the demo hairstyle in full-strand mode (every wisp's count scaled to about this
  // total; 0: the demo's own 15,449, whose 457,690 masses take seconds a frame on a CPU device).
  std::uint64_t fullStrands = 1000;
  std::uint32_t seed = 2008;
  float maxGustG = 1000.0f;        // the strongest gust, in g
};

int runSoak(const SoakOptions& options, const DeviceOptions& device);

} // namespace hs::app
