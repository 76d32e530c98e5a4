#include "HairSlices.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace hs::compute {

HairLayout sliceLayout(const HairLayout& layout, WispRange range) {
  if (range.first + range.count > layout.wisps.size() || range.count == 0)
    throw std::invalid_argument("sliceLayout: wisps [" + std::to_string(range.first) + ", +" +
                                std::to_string(range.count) + ") outside the layout's " +
                                std::to_string(layout.wisps.size()));
  const gpu::WispGpu& first = layout.wisps[range.first];
  const gpu::WispGpu& last = layout.wisps[range.first + range.count - 1];
  const std::uint32_t cpBegin = first.firstControlPoint, cpEnd = last.firstControlPoint + last.controlPointCount;
  const std::uint32_t strandBegin = first.firstStrand, strandEnd = last.firstStrand + last.strandCount;
  const std::uint32_t pointBase = layout.strands[strandBegin].firstPoint;
  const std::uint32_t renderBase = layout.strands[strandBegin].firstRenderPoint;

  HairLayout out;
  out.wisps.assign(layout.wisps.begin() + range.first, layout.wisps.begin() + range.first + range.count);
  for (gpu::WispGpu& w : out.wisps) {
    w.firstControlPoint -= cpBegin;
    w.firstStrand -= strandBegin;
  }
  out.controlPoints.assign(layout.controlPoints.begin() + cpBegin, layout.controlPoints.begin() + cpEnd);
  out.strands.assign(layout.strands.begin() + strandBegin, layout.strands.begin() + strandEnd);
  for (gpu::StrandGpu& s : out.strands) {
    s.wisp -= range.first;
    s.firstPoint -= pointBase;
    s.firstRenderPoint -= renderBase;
    out.strandPointCount = s.firstPoint + s.pointCount;
    out.renderPointCount = s.firstRenderPoint + s.renderPointCount;
    out.maxRenderPointsPerStrand = std::max(out.maxRenderPointsPerStrand, s.renderPointCount);
  }
  // Explicit offsets are indexed like strand points.
  if (!layout.explicitOffsets.empty())
    out.explicitOffsets.assign(layout.explicitOffsets.begin() + pointBase,
                               layout.explicitOffsets.begin() + pointBase + out.strandPointCount);
  return out;
}

KeyFrameTimeline sliceTimeline(const KeyFrameTimeline& timeline, const HairLayout& layout, WispRange range) {
  const gpu::WispGpu& first = layout.wisps[range.first];
  const gpu::WispGpu& last = layout.wisps[range.first + range.count - 1];
  const std::uint32_t cpBegin = first.firstControlPoint, cpEnd = last.firstControlPoint + last.controlPointCount;
  const std::uint32_t tracks = timeline.trackCount();
  KeyFrameTimeline out;
  out.tracks.assign(timeline.tracks.begin() + range.first, timeline.tracks.begin() + range.first + range.count);
  out.keyStarts = timeline.keyStarts;
  out.nodesPerKey = cpEnd - cpBegin;
  for (std::uint32_t k = 0; k < timeline.keyCount(); ++k) {
    const auto key = timeline.keyNodes.begin() + std::ptrdiff_t{k} * timeline.nodesPerKey;
    out.keyNodes.insert(out.keyNodes.end(), key + cpBegin, key + cpEnd);
  }
  for (std::uint32_t t = 0; t < timeline.transitionCount(); ++t)
    for (std::uint32_t w = range.first; w < range.first + range.count; ++w) {
      gpu::KeyTransitionGpu transition = timeline.transitions[std::size_t{t} * tracks + w];
      transition.firstNode -= cpBegin;
      out.transitions.push_back(transition);
    }
  return out;
}

PhysicsModel sliceModel(const PhysicsModel& model, const HairLayout& layout, WispRange range) {
  const gpu::WispGpu& first = layout.wisps[range.first];
  const gpu::WispGpu& last = layout.wisps[range.first + range.count - 1];
  const std::uint32_t cpBegin = first.firstControlPoint, cpEnd = last.firstControlPoint + last.controlPointCount;
  PhysicsModel out;
  out.rest.assign(model.rest.begin() + cpBegin, model.rest.begin() + cpEnd);
  out.masses.assign(model.masses.begin() + cpBegin, model.masses.begin() + cpEnd);
  out.rootFrames.assign(model.rootFrames.begin() + range.first, model.rootFrames.begin() + range.first + range.count);
  out.params = model.params;
  out.params.wispCount = range.count;
  out.sweeps = model.sweeps;
  return out;
}

std::vector<WispRange> partitionWisps(const HairLayout& layout, std::uint64_t maxBindingBytes, bool fullStrands) {
  // The bytes each binding of a batch would hold; a batch closes before any would pass the limit.
  struct Load {
    std::uint64_t renderPoints = 0, strandPoints = 0, strands = 0, controlPoints = 0;
    bool fits(std::uint64_t limit) const {
      // The render points' buffer holds one spare point (HairBuffers).
      return renderPoints + sizeof(glm::vec4) <= limit && strandPoints <= limit && strands <= limit &&
             controlPoints <= limit;
    }
  };
  auto loadOf = [&](const gpu::WispGpu& w) {
    Load l;
    for (std::uint32_t s = w.firstStrand; s < w.firstStrand + w.strandCount; ++s) {
      l.renderPoints += std::uint64_t{layout.strands[s].renderPointCount} * sizeof(glm::vec4);
      // Full strands: every strand point becomes a mass with rest data and a frame (48 bytes).
      l.strandPoints += std::uint64_t{layout.strands[s].pointCount} * (fullStrands ? 48u : sizeof(glm::vec4));
    }
    l.strands = std::uint64_t{w.strandCount} * sizeof(gpu::StrandRootGpu); // roots; wisps and root frames in full mode
    l.controlPoints = std::uint64_t{w.controlPointCount} * sizeof(gpu::MassRestGpu);
    return l;
  };
  std::vector<WispRange> ranges;
  Load current;
  WispRange range;
  for (std::uint32_t i = 0; i < layout.wispCount(); ++i) {
    const Load l = loadOf(layout.wisps[i]);
    if (!l.fits(maxBindingBytes))
      throw std::invalid_argument("wisps[" + std::to_string(i) + "]: does not fit one storage binding of " +
                                  std::to_string(maxBindingBytes) + " bytes on its own");
    Load next = current;
    next.renderPoints += l.renderPoints;
    next.strandPoints += l.strandPoints;
    next.strands += l.strands;
    next.controlPoints += l.controlPoints;
    if (range.count > 0 && !next.fits(maxBindingBytes)) {
      ranges.push_back(range);
      range = {i, 0};
      next = l;
    }
    current = next;
    ++range.count;
  }
  if (range.count > 0) ranges.push_back(range);
  return ranges;
}

} // namespace hs::compute
