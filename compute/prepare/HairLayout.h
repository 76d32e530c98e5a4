// Packs captured wisps into the flat GPU arrays the formation kernels read: one WispGpu per wisp,
// its control points, and one StrandGpu per strand (skeleton first), with the offsets of every
// strand's control points and render points. Pure host code; validates counts before anything is
// allocated on the device.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "StrokeCapture.h"
#include "hair_shared.h"

namespace hs::compute {

struct WispStyle {
  std::uint32_t strandCount = 100;
  float thicknessRoot = 0.0012f;
  float thicknessTip = 0.0004f;
  float thicknessJitter = 0.25f; // per-strand relative width variation, in [0,1)
  std::uint32_t seed = 1;
};

struct WispInput {
  const CapturedWisp* wisp = nullptr;
  WispStyle style;
  // An explicit (imported) wisp: every strand, the skeleton included, keeps the points it was given
  // (kStrandExplicit). `imitators` are the strands after the skeleton (each 2 to kMaxControlPoints
  // points, root first); style.strandCount must be 1 + imitators.size(). `rootNormal` is the scalp
  // normal at the skeleton's root (the patch's at wisp->rootUV, as the spiral-roots pass finds it).
  bool explicitStrands = false;
  std::span<const std::vector<glm::vec3>> imitators;
  glm::vec3 rootNormal{0.0f, 1.0f, 0.0f};
};

struct FormationSettings {
  float spiralStepRadians = 0.5235987756f; // 30 degrees, as in Fig. 4
  float fuzzinessRadius = 0.01f;
  std::uint32_t samplesPerSegment = 4;
};

class LayoutError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct HairLayout {
  std::vector<gpu::WispGpu> wisps;
  std::vector<gpu::ControlPointGpu> controlPoints;
  std::vector<gpu::StrandGpu> strands;
  // One per strand point when any strand is explicit (zero for formed strands), else empty.
  std::vector<glm::vec4> explicitOffsets;
  std::uint32_t strandPointCount = 0;
  std::uint32_t renderPointCount = 0;
  std::uint32_t maxRenderPointsPerStrand = 0;

  std::uint32_t wispCount() const { return static_cast<std::uint32_t>(wisps.size()); }
  // The most control points of any wisp (0 for none).
  std::uint32_t longestSkeleton() const {
    std::uint32_t n = 0;
    for (const gpu::WispGpu& w : wisps) n = std::max(n, w.controlPointCount);
    return n;
  }
  std::uint32_t strandCount() const { return static_cast<std::uint32_t>(strands.size()); }
};

// No wisps give an empty layout (a bare head). Throws LayoutError naming the wisp for a strand
// count outside [1, 20000], fewer than 2 or more
// than kMaxControlPoints control points, samplesPerSegment outside [1, kMaxSamplesPerSegment], or
// totals that overflow 32-bit indices; for an explicit wisp also for a strand count that is not
// 1 + its imitators or an imitator with fewer than 2 or more than kMaxControlPoints points.
HairLayout buildHairLayout(std::span<const WispInput> wisps, const FormationSettings& settings);

} // namespace hs::compute
