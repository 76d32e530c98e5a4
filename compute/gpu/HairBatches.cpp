#include "HairBatches.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "Context.h"
#include "FullStrands.h"
#include "GpuTimer.h"
#include "HeadDistanceBuffers.h"
#include "Simulation.h"
#include "WispFormation.h"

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
      return renderPoints <= limit && strandPoints <= limit && strands <= limit && controlPoints <= limit;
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

HairBatches::HairBatches(const engine::Context& context, PreparedScene& prepared, const Scene& scene,
                         const HeadDistanceBuffers& head, float renderMargin, std::uint64_t maxBindingBytes) {
  if (maxBindingBytes == 0) maxBindingBytes = context.limits().maxStorageBufferRange;
  const bool full = scene.physics.fullStrands;
  const std::vector<WispRange> ranges = partitionWisps(prepared.layout, maxBindingBytes, full);
  mBatches.reserve(ranges.size());
  // The head is lent to each batch while its physics model (and full strands) are built.
  struct HeadLoan {
    std::unique_ptr<Head>& owner;
    std::unique_ptr<Head>& borrower;
    ~HeadLoan() { owner = std::move(borrower); }
  };
  for (const WispRange& range : ranges) {
    Batch batch{PreparedScene{std::move(prepared.head), prepared.patch,
                              std::vector<CapturedWisp>(prepared.wisps.begin() + range.first,
                                                        prepared.wisps.begin() + range.first + range.count),
                              sliceLayout(prepared.layout, range), nullptr, prepared.forceGrid, prepared.forceSegments},
                nullptr, nullptr};
    {
      HeadLoan loan{prepared.head, batch.scene.head};
      if (full) batch.scene = expandToFullStrands(context, std::move(batch.scene), scene);
      batch.formation = std::make_unique<WispFormation>(context, batch.scene.layout, batch.scene.patch, &head, renderMargin);
      if (scene.physics.enabled)
        batch.simulation = std::make_unique<Simulation>(context, batch.scene, scene, *batch.formation,
                                                        *prepared.distance, head);
    }
    mBatches.push_back(std::move(batch));
  }
}

HairBatches::~HairBatches() {
  // Simulations refer to their formations: destroy them first.
  for (Batch& b : mBatches) b.simulation.reset();
}

void HairBatches::recordFrame(VkCommandBuffer cmd, engine::GpuTimer* timer, std::uint32_t frame) const {
  for (const Batch& b : mBatches) {
    if (b.simulation)
      b.simulation->recordFrame(cmd, timer, frame);
    else
      b.formation->record(cmd, timer);
  }
}

std::uint32_t HairBatches::passesPerFrame() const {
  return static_cast<std::uint32_t>(mBatches.size()) * (WispFormation::kPassCount + Simulation::kPassCount);
}

std::uint64_t HairBatches::strandCount() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches) n += b.scene.layout.strandCount();
  return n;
}

std::uint64_t HairBatches::strandPointCount() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches) n += b.scene.layout.strandPointCount;
  return n;
}

std::uint64_t HairBatches::renderPointCount() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches) n += b.scene.layout.renderPointCount;
  return n;
}

std::uint64_t HairBatches::massCount() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches) n += b.scene.layout.controlPoints.size();
  return n;
}

std::uint64_t HairBatches::deviceBytes() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches) {
    n += b.formation->buffers().deviceBytes();
    if (b.simulation) {
      const DynamicsBuffers& d = b.simulation->buffers();
      n += d.masses.size() + d.rest.size() + d.rootFrames.size() + d.params.size();
      const ForceFieldBuffers& f = b.simulation->field().buffers();
      n += f.grid.size() + f.segments.size() + f.forces.size();
    }
  }
  return n;
}

} // namespace hs::compute
