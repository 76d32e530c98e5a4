#include "Passes.h"

#include "ForceFieldBuffers.h"
#include "HairLayout.h"
#include "PreparedScene.h"
#include "hair_shared.h"
#include "keyframe_shared.h"

namespace hs::compute {

static_assert([] {
  for (std::size_t i = 0; i < kPasses.size(); ++i)
    if (static_cast<std::size_t>(kPasses[i].pass) != i) return false;
  return true;
}(), "kPasses is indexed by Pass");

namespace {

// Strand points of imitators of wisps with any fuzziness: the only points the fuzziness pass moves.
std::uint64_t fuzzyPoints(const HairLayout& l) {
  std::uint64_t fuzzy = 0;
  for (const gpu::WispGpu& w : l.wisps) {
    bool any = false;
    for (std::uint32_t j = 1; j < w.controlPointCount; ++j)
      any = any || l.controlPoints[w.firstControlPoint + j].fuzziness > 0.0f;
    if (!any) continue;
    for (std::uint32_t s = w.firstStrand + 1; s < w.firstStrand + w.strandCount; ++s) fuzzy += l.strands[s].pointCount;
  }
  return fuzzy;
}

} // namespace

std::uint64_t passBytes(Pass pass, const HairLayout& l, const PreparedScene& prepared, bool hybrid) {
  const std::uint64_t W = l.wispCount(), S = l.strandCount(), CP = l.controlPoints.size();
  const std::uint64_t SP = l.strandPointCount, RP = l.renderPointCount;
  switch (pass) {
  case Pass::KeyFrames: { // both keys' nodes read, the skeletons written, each track's transition and wisp
    const std::uint64_t path =
        CP * 3 * sizeof(gpu::ControlPointGpu) + W * (sizeof(gpu::KeyTransitionGpu) + sizeof(gpu::WispGpu));
    // The hybrid: the rest state written, each track's root frame read and root mass written.
    return hybrid ? path + CP * sizeof(gpu::MassRestGpu) + W * (sizeof(gpu::FrameGpu) + sizeof(gpu::MassGpu)) : path;
  }
  case Pass::ForceField: { // each cell's start and entries (and their groups) read, the frame's field written
    const SparseForceField f = sparseForceField(prepared.forceGrid, prepared.forceSegments, prepared.forceFalloffCells);
    const std::uint64_t cells = f.cellStarts.size() - 1;
    return f.cellStarts.size() * sizeof(std::uint32_t) + f.entries.size() * sizeof(gpu::ForceEntryGpu) + cells * 16 +
           f.groups.size() * sizeof(gpu::ForceGroupGpu);
  }
  case Pass::Dynamics: // masses and rest data read and written once, control points and frames written
    return CP * (2 * sizeof(gpu::MassGpu) + sizeof(gpu::MassRestGpu) + 16 + sizeof(gpu::FrameGpu)) +
           W * (sizeof(gpu::FrameGpu) + sizeof(gpu::WispGpu));
  case Pass::SpiralRoots: return S * (sizeof(gpu::StrandGpu) + sizeof(gpu::StrandRootGpu));
  case Pass::SkeletonFrames: return CP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu)) + W * sizeof(gpu::WispGpu);
  case Pass::ImitatorOffsets:
    return S * (sizeof(gpu::StrandGpu) + sizeof(gpu::StrandRootGpu)) +
           CP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu)) + SP * 16;
  case Pass::Fuzziness: return S * sizeof(gpu::StrandGpu) + fuzzyPoints(l) * 32;
  case Pass::SplineExpand: return S * sizeof(gpu::StrandGpu) + SP * 16 + RP * 16;
  case Pass::HeadCollision: return S * sizeof(gpu::StrandGpu) + RP * 32;
  case Pass::StrandFormation: // the skeletons read; roots, strand and render points written once
    return S * (sizeof(gpu::StrandGpu) + sizeof(gpu::StrandRootGpu)) +
           CP * (sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu)) + SP * 16 + RP * 16;
  case Pass::LineStrips:
  case Pass::Render: return 0;
  }
  return 0;
}

} // namespace hs::compute
