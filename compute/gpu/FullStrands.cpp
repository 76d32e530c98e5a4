#include "FullStrands.h"

#include "Buffer.h"
#include "WispFormation.h"

namespace hs::compute {

PreparedScene expandToFullStrands(const engine::Context& context, PreparedScene&& prepared, const Scene& scene) {
  const HairLayout& layout = prepared.layout;
  std::vector<glm::vec4> strandPoints;
  std::vector<gpu::StrandRootGpu> roots;
  {
    WispFormation formation(context, layout, prepared.patch);
    formation.run();
    strandPoints = engine::readBufferAs<glm::vec4>(context, formation.buffers().strandPoints);
    roots = engine::readBufferAs<gpu::StrandRootGpu>(context, formation.buffers().roots);
  }

  PreparedScene out{std::move(prepared.head), prepared.patch, {}, {}, std::move(prepared.distance),
                    prepared.forceGrid, std::move(prepared.forceSegments), prepared.forceFalloffCells};
  out.wisps.reserve(layout.strands.size());
  std::vector<WispStyle> styles;
  styles.reserve(layout.strands.size());
  for (std::size_t i = 0; i < layout.strands.size(); ++i) {
    const gpu::StrandGpu& s = layout.strands[i];
    const gpu::WispGpu& w = layout.wisps[s.wisp];
    CapturedWisp wisp;
    wisp.rootUV = roots[i].uv;
    for (std::uint32_t j = 0; j < s.pointCount; ++j) {
      const glm::vec4 p = strandPoints[s.firstPoint + j];
      // Offsets and fuzziness are already in the points: each strand is its own skeleton now.
      wisp.points.push_back({glm::vec3(p), 0.0f, 0.0f});
    }
    out.wisps.push_back(std::move(wisp));
    WispStyle style;
    style.strandCount = 1;
    style.thicknessRoot = w.thicknessRoot * s.thicknessScale;
    style.thicknessTip = w.thicknessTip * s.thicknessScale;
    style.thicknessJitter = 0.0f;
    style.seed = w.seed;
    styles.push_back(style);
  }
  std::vector<WispInput> inputs;
  inputs.reserve(out.wisps.size());
  for (std::size_t i = 0; i < out.wisps.size(); ++i) {
    inputs.push_back({&out.wisps[i], styles[i]});
    // An imported strand keeps its own root (off the patch) as the skeleton of its own wisp.
    if (layout.strands[i].flags & gpu::kStrandExplicit) {
      inputs.back().explicitStrands = true;
      inputs.back().rootNormal = glm::vec3(roots[i].normal);
    }
  }
  out.layout = buildHairLayout(inputs, formationSettings(scene));
  return out;
}

} // namespace hs::compute
