#include "Frame.h"

#include <stdexcept>
#include <string>

#include "Barriers.h"
#include "Context.h"
#include "FullStrands.h"
#include "GpuTimer.h"
#include "HeadDistanceBuffers.h"
#include "KeyFramePlayer.h"
#include "Simulation.h"
#include "WispFormation.h"

namespace hs::compute {

namespace {

// The wisps of `range` as a prepared scene of their own (the head stays with `prepared`).
std::unique_ptr<PreparedScene> sliceOf(const PreparedScene& prepared, WispRange range) {
  auto slice = std::make_unique<PreparedScene>(PreparedScene{
      nullptr, prepared.patch,
      std::vector<CapturedWisp>(prepared.wisps.begin() + range.first, prepared.wisps.begin() + range.first + range.count),
      sliceLayout(prepared.layout, range), nullptr, prepared.forceGrid, prepared.forceSegments, prepared.forceFalloffCells,
      std::nullopt});
  if (prepared.keyFrames) slice->keyFrames = sliceTimeline(*prepared.keyFrames, prepared.layout, range);
  return slice;
}

} // namespace

Frame::Frame(const engine::Context& context, PreparedScene& prepared, const Scene& scene, Motion motion,
             const HeadDistanceBuffers& head, float renderMargin, std::uint64_t maxBindingBytes)
    : mMotion(motion), mFrameSeconds(1.0f / scene.physics.frameRate) {
  if (motion == Motion::KeyFrames && !prepared.keyFrames)
    throw std::invalid_argument("key-frame playback: the scene has no key frames");
  if (motion == Motion::KeyFrames) mTimeline = &*prepared.keyFrames;
  if (maxBindingBytes == 0) maxBindingBytes = context.limits().maxStorageBufferRange;
  const bool full = motion == Motion::Physics && scene.physics.fullStrands;
  const std::uint64_t needed = estimateDeviceBytes(prepared.layout, full);
  const std::uint64_t heap = context.deviceHeapBytes();
  if (needed > heap)
    throw std::invalid_argument("hair: " + std::to_string(prepared.layout.strandCount()) + " strands with " +
                                std::to_string(prepared.layout.renderPointCount) + " render points" +
                                (full ? ", every strand simulated," : "") + " need about " +
                                std::to_string(needed >> 20) + " MiB of device memory, over the " +
                                std::to_string(heap >> 20) + " MiB heap of " +
                                context.deviceName() + ": fewer strands (wisps[].strands), or fewer render "
                                "points per segment (render.samplesPerSegment)");
  std::vector<WispRange> ranges = partitionWisps(prepared.layout, maxBindingBytes, full);
  if (ranges.empty()) ranges.push_back({0, 0}); // a bare head: one batch of no hair
  mBatches.reserve(ranges.size());
  for (const WispRange& range : ranges) {
    Batch& batch = mBatches.emplace_back();
    batch.wisps = range;
    batch.scene = &prepared;
    if (ranges.size() > 1 || (full && range.count > 0)) {
      batch.slice = sliceOf(prepared, range);
      batch.scene = batch.slice.get();
    }
    // The head is lent to a slice while its full strands and its physics model are built.
    struct GiveBack {
      std::unique_ptr<Head>& owner;
      PreparedScene* slice;
      ~GiveBack() {
        if (slice && slice->head) owner = std::move(slice->head);
      }
    } giveBack{prepared.head, batch.slice.get()};
    if (batch.slice) batch.slice->head = std::move(prepared.head);
    if (batch.slice && full) {
      PreparedScene expanded = expandToFullStrands(context, std::move(*batch.slice), scene);
      *batch.slice = std::move(expanded);
    }
    const PreparedScene& s = *batch.scene;
    batch.formation = std::make_unique<WispFormation>(context, s.layout, s.patch, &head, renderMargin);
    if (motion == Motion::Physics) {
      batch.formation->keepRestLengths(); // from the skeletons as drawn, before the physics moves them
      batch.simulation = std::make_unique<Simulation>(context, s, scene, *batch.formation, *prepared.distance, head);
    }
    if (motion == Motion::KeyFrames)
      batch.player = std::make_unique<KeyFramePlayer>(context, s, scene, *batch.formation, head, range.first);
  }
}

Frame::~Frame() {
  // The passes of the physics and the key frames refer to their formation's buffers.
  for (Batch& b : mBatches) b.simulation.reset(), b.player.reset();
}

void Frame::record(VkCommandBuffer cmd, engine::GpuTimer* timer, std::uint64_t frame) const {
  const auto mark = [&](Pass pass) {
    if (timer) timer->mark(cmd, std::string(passName(pass)));
  };
  const float seconds = static_cast<float>(static_cast<double>(frame) * mFrameSeconds);
  // Batches share nothing they write: no barrier between them.
  for (const Batch& b : mBatches) {
    const WispFormation& formation = *b.formation;
    if (const KeyFramePlayer* player = b.player.get()) {
      const KeyFrameTimeline::Position at = player->timeline().at(frame);
      player->interpolate().record(cmd, at.transition, at.t, seconds); // skeletons and roots on the path
      mark(Pass::KeyFrames);
      engine::computeToCompute(cmd);
      if (const KeyFramePlayer::Hybrid* hybrid = player->hybridPasses()) {
        hybrid->targets.record(cmd); // the path becomes what the masses are pulled toward
        mark(Pass::KeyTargets);
        hybrid->field.record(cmd, seconds);
        mark(Pass::ForceField);
        engine::computeToCompute(cmd);
        hybrid->dynamics.record(cmd); // masses, then the skeletons' control points
        mark(Pass::Dynamics);
        engine::computeToCompute(cmd);
      }
      formation.record(cmd, timer); // roots move in (u,v) between keys: every formation pass
    } else if (const Simulation* simulation = b.simulation.get()) {
      if (frame == 0) {
        formation.recordRoots(cmd, timer); // the roots never move afterwards
        engine::computeToCompute(cmd);
      }
      simulation->field().record(cmd, seconds); // the GSFS field at this time
      mark(Pass::ForceField);
      engine::computeToCompute(cmd);
      simulation->dynamics().record(cmd); // masses, every sub-step; then control points from masses + details
      mark(Pass::Dynamics);
      engine::computeToCompute(cmd);
      formation.recordFollowers(cmd, timer); // imitators, fuzziness, render points, collision
    } else {
      formation.record(cmd, timer); // the hairstyle at rest
    }
  }
}

std::vector<Pass> Frame::passes(std::uint64_t frame) const {
  std::vector<Pass> out;
  for (const Batch& b : mBatches) {
    if (b.player) {
      out.push_back(Pass::KeyFrames);
      if (b.player->hybrid())
        out.insert(out.end(), {Pass::KeyTargets, Pass::ForceField, Pass::Dynamics});
      out.push_back(Pass::SpiralRoots);
    } else if (b.simulation) {
      if (frame == 0) out.push_back(Pass::SpiralRoots);
      out.insert(out.end(), {Pass::ForceField, Pass::Dynamics});
    } else {
      out.push_back(Pass::SpiralRoots);
    }
    if (b.formation->fused()) {
      out.insert(out.end(), {Pass::SkeletonFrames, Pass::StrandFormation});
    } else {
      out.insert(out.end(), {Pass::SkeletonFrames, Pass::ImitatorOffsets, Pass::Fuzziness, Pass::SplineExpand});
      if (b.formation->collides()) out.push_back(Pass::HeadCollision);
    }
  }
  return out;
}

std::uint32_t Frame::timerSlots(std::uint32_t extra) const {
  return static_cast<std::uint32_t>(passes(0).size()) + 1 + extra; // frame 0 records the most
}

bool Frame::hybrid() const { return !mBatches.empty() && mBatches.front().player && mBatches.front().player->hybrid(); }

std::uint64_t Frame::strandCount() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches) n += b.scene->layout.strandCount();
  return n;
}

std::uint64_t Frame::renderPointCount() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches) n += b.scene->layout.renderPointCount;
  return n;
}

std::uint64_t Frame::massCount() const {
  std::uint64_t n = 0;
  for (const Batch& b : mBatches)
    if (b.simulation || (b.player && b.player->hybrid())) n += b.scene->layout.controlPoints.size();
  return n;
}

std::uint64_t Frame::estimateDeviceBytes(const HairLayout& l, bool fullStrands) {
  const std::uint64_t S = l.strandCount(), SP = l.strandPointCount, RP = l.renderPointCount, CP = l.controlPoints.size();
  const std::uint64_t perControlPoint =
      sizeof(gpu::ControlPointGpu) + sizeof(gpu::FrameGpu) + sizeof(gpu::MassGpu) + sizeof(gpu::MassRestGpu);
  std::uint64_t bytes = RP * 16 + SP * (16 + 4) + S * (sizeof(gpu::StrandGpu) + sizeof(gpu::StrandRootGpu)) +
                        CP * perControlPoint;
  if (fullStrands) bytes += SP * perControlPoint + S * (sizeof(gpu::WispGpu) + 2 * sizeof(gpu::FrameGpu));
  return bytes;
}

std::uint64_t Frame::deviceBytes() const {
  std::uint64_t n = 0;
  const auto physicsBytes = [](const DynamicsBuffers& d, const ForceFieldPass& field) {
    const ForceFieldBuffers& f = field.buffers();
    return d.masses.size() + d.rest.size() + d.rootFrames.size() + d.params.size() + f.grid.size() +
           f.groups.size() + f.cellStarts.size() + f.entries.size() + f.forces.size();
  };
  for (const Batch& b : mBatches) {
    n += b.formation->buffers().deviceBytes();
    if (b.simulation) n += physicsBytes(b.simulation->buffers(), b.simulation->field());
    if (b.player && b.player->hybridPasses())
      n += physicsBytes(b.player->hybridPasses()->buffers, b.player->hybridPasses()->field);
  }
  return n;
}

void Frame::setLevel(float level) const {
  for (const Batch& b : mBatches) b.formation->setLevel(level);
}

} // namespace hs::compute
