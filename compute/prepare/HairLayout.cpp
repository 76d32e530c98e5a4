#include "HairLayout.h"

#include <cmath>
#include <limits>
#include <string>

#include "ExplicitStrands.h"
#include "Hash.h"
#include "Scene.h"

namespace hs::compute {

namespace {
[[noreturn]] void fail(std::size_t wisp, const std::string& what) {
  throw LayoutError("wisps[" + std::to_string(wisp) + "]: " + what);
}
} // namespace

HairLayout buildHairLayout(std::span<const WispInput> wisps, const FormationSettings& settings) {
  if (settings.samplesPerSegment < 1 || settings.samplesPerSegment > gpu::kMaxSamplesPerSegment)
    throw LayoutError("samplesPerSegment must be in [1, " + std::to_string(gpu::kMaxSamplesPerSegment) + "], got " +
                      std::to_string(settings.samplesPerSegment));
  if (!std::isfinite(settings.spiralStepRadians) || settings.spiralStepRadians <= 0.0f)
    throw LayoutError("spiral step must be a positive angle");
  if (!std::isfinite(settings.fuzzinessRadius) || settings.fuzzinessRadius < 0.0f)
    throw LayoutError("fuzziness radius must be a finite non-negative length");

  HairLayout layout;
  std::uint64_t strandPoints = 0;
  std::uint64_t renderPoints = 0;
  for (std::size_t w = 0; w < wisps.size(); ++w) {
    const CapturedWisp& wisp = *wisps[w].wisp;
    const WispStyle& style = wisps[w].style;
    const std::size_t pointCount = wisp.points.size();
    if (pointCount < 2) fail(w, "needs at least 2 control points, got " + std::to_string(pointCount));
    if (pointCount > gpu::kMaxControlPoints)
      fail(w, "has " + std::to_string(pointCount) + " control points, at most " +
                  std::to_string(gpu::kMaxControlPoints) + " are supported");
    if (style.strandCount < 1 || style.strandCount > kMaxStrandsPerWisp)
      fail(w, "strand count must be in [1, " + std::to_string(kMaxStrandsPerWisp) + "], got " +
                  std::to_string(style.strandCount));
    if (!(style.thicknessRoot > 0.0f) || !(style.thicknessTip > 0.0f) || !std::isfinite(style.thicknessRoot) ||
        !std::isfinite(style.thicknessTip))
      fail(w, "thickness must be positive and finite");

    gpu::WispGpu g{};
    g.firstControlPoint = static_cast<std::uint32_t>(layout.controlPoints.size());
    g.controlPointCount = static_cast<std::uint32_t>(pointCount);
    g.firstStrand = static_cast<std::uint32_t>(layout.strands.size());
    g.strandCount = style.strandCount;
    g.rootUV = wisp.rootUV;
    g.seed = style.seed;
    g.samplesPerSegment = settings.samplesPerSegment;
    g.spiralStep = settings.spiralStepRadians;
    g.fuzzinessRadius = settings.fuzzinessRadius;
    g.thicknessRoot = style.thicknessRoot;
    g.thicknessTip = style.thicknessTip;
    layout.wisps.push_back(g);

    for (const CapturedPoint& p : wisp.points) {
      gpu::ControlPointGpu cp{};
      cp.position = glm::vec4(p.position, 1.0f);
      cp.closeness = p.closeness;
      cp.fuzziness = p.fuzziness;
      layout.controlPoints.push_back(cp);
    }

    std::vector<glm::vec3> skeleton;
    std::vector<gpu::FrameGpu> restFrames;
    if (wisps[w].explicitStrands) {
      if (style.strandCount != 1 + wisps[w].imitators.size())
        fail(w, "an explicit wisp's strand count must be 1 + its " + std::to_string(wisps[w].imitators.size()) +
                    " imitators, got " + std::to_string(style.strandCount));
      for (std::size_t k = 0; k < wisps[w].imitators.size(); ++k) {
        const std::size_t n = wisps[w].imitators[k].size();
        if (n < 2 || n > gpu::kMaxControlPoints)
          fail(w, "imitator " + std::to_string(k) + " has " + std::to_string(n) + " points, expected 2 to " +
                      std::to_string(gpu::kMaxControlPoints));
      }
      for (const CapturedPoint& p : wisp.points) skeleton.push_back(p.position);
      restFrames = skeletonRestFrames(skeleton, wisps[w].rootNormal);
      // Explicit offsets are indexed like strand points: formed strands before this one get zeros.
      layout.explicitOffsets.resize(static_cast<std::size_t>(strandPoints), glm::vec4(0.0f));
    }

    for (std::uint32_t k = 0; k < style.strandCount; ++k) {
      const bool isExplicit = wisps[w].explicitStrands;
      const std::size_t strandPointsHere = isExplicit && k > 0 ? wisps[w].imitators[k - 1].size() : pointCount;
      const std::uint32_t perStrandRender =
          static_cast<std::uint32_t>((strandPointsHere - 1) * settings.samplesPerSegment + 1);
      layout.maxRenderPointsPerStrand = std::max(layout.maxRenderPointsPerStrand, perStrandRender);
      gpu::StrandGpu s{};
      s.wisp = static_cast<std::uint32_t>(w);
      s.imitatorIndex = k;
      s.firstPoint = static_cast<std::uint32_t>(strandPoints);
      s.pointCount = static_cast<std::uint32_t>(strandPointsHere);
      s.firstRenderPoint = static_cast<std::uint32_t>(renderPoints);
      s.renderPointCount = perStrandRender;
      if (isExplicit) {
        s.flags = gpu::kStrandExplicit;
        if (k == 0) {
          // The skeleton follows itself: its root, then zero offsets at its own control points.
          layout.explicitOffsets.emplace_back(skeleton[0], 0.0f);
          for (std::size_t j = 1; j < pointCount; ++j)
            layout.explicitOffsets.emplace_back(0.0f, 0.0f, 0.0f, static_cast<float>(j));
        } else {
          const std::vector<glm::vec4> offsets = explicitOffsets(skeleton, restFrames, wisps[w].imitators[k - 1]);
          layout.explicitOffsets.insert(layout.explicitOffsets.end(), offsets.begin(), offsets.end());
        }
      } else if (!layout.explicitOffsets.empty()) {
        layout.explicitOffsets.resize(layout.explicitOffsets.size() + strandPointsHere, glm::vec4(0.0f));
      }
      // The skeleton keeps the nominal width; imitators vary around it (the thickness distribution t_ij).
      const float jitter = k == 0 ? 0.0f : 2.0f * unitFloat(pcgHash(style.seed * 0x85EBCA6Bu ^ pcgHash(k))) - 1.0f;
      s.thicknessScale = 1.0f + style.thicknessJitter * jitter;
      layout.strands.push_back(s);
      strandPoints += strandPointsHere;
      renderPoints += perStrandRender;
      if (renderPoints > std::numeric_limits<std::uint32_t>::max())
        throw LayoutError("more than 2^32 render points: reduce strands, control points or samplesPerSegment");
    }
  }
  layout.strandPointCount = static_cast<std::uint32_t>(strandPoints);
  layout.renderPointCount = static_cast<std::uint32_t>(renderPoints);
  return layout;
}

} // namespace hs::compute
