// How pen input becomes wisp style (§3.3): pressure -> closeness, tilt -> fuzziness. Each is a
// configurable curve, so an artist can tune how hard to press for a fanned-out wisp.
#pragma once

namespace hs::compute {

// output = outputMin + (outputMax - outputMin) * clamp((x - inputMin) / (inputMax - inputMin), 0, 1)^gamma
struct StyleCurve {
  float inputMin = 0.0f;
  float inputMax = 1.0f;
  float outputMin = 0.0f;
  float outputMax = 1.0f;
  float gamma = 1.0f;

  float operator()(float x) const;
};

struct StyleMapping {
  // Pen pressure in [0,1] -> Archimedes spiral coefficient, patch-uv units per radian. More pressure,
  // larger spacing between the strands of a wisp: the wisp fans out.
  StyleCurve pressureToCloseness{0.0f, 1.0f, 0.0004f, 0.0016f, 1.0f};
  // Pen tilt from vertical in degrees -> fuzziness in [0,1].
  StyleCurve tiltToFuzziness{5.0f, 60.0f, 0.0f, 1.0f, 1.0f};
};

} // namespace hs::compute
