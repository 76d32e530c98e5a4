#include "Frame.h"

#include <stdexcept>
#include <string>

#include "Barriers.h"
#include "Context.h"
#include "FullStrands.h"
#include "GpuTimer.h"
#include "HeadDistanceBuffers.h"
#include "ForceFieldPass.h"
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
  const float seconds = secondsAt(frame);
  // Batches share nothing they write: no barrier between them.
  for (const Batch& b : mBatches) {
    const WispFormation& formation = *b.formation;
    // The GSFS field at this time, while a stroke acts; the dynamics are told whether one does.
    const auto field = [&](const ForceFieldPass& pass) {
      if (!pass.acts(seconds)) return false;
      pass.record(cmd, seconds);
      mark(Pass::ForceField);
      return true;
    };
    if (const KeyFramePlayer* player = b.player.get()) {
      const KeyFramePlayer::Hybrid* hybrid = player->hybridPasses();
      const bool forces = hybrid && field(hybrid->field); // no barrier: the interpolation writes none of its buffers
      // Skeletons and roots on the path (the hybrid: also what the masses are pulled toward).
      const KeyFrameTimeline::Position at = player->timeline().at(frame);
      player->interpolate().record(cmd, at.transition, at.t, seconds);
      mark(Pass::KeyFrames);
      engine::computeToCompute(cmd);
      if (hybrid) {
        hybrid->dynamics.record(cmd, forces); // masses, then the skeletons' control points and frames
        mark(Pass::Dynamics);
        engine::computeToCompute(cmd);
      } else {
        formation.recordFrames(cmd, timer);
      }
      formation.recordStrands(cmd, timer, true); // roots move in (u,v) between keys
    } else if (const Simulation* simulation = b.simulation.get()) {
      const bool forces = field(simulation->field());
      if (forces) engine::computeToCompute(cmd);
      // Masses, every sub-step; then control points from masses + details.
      simulation->dynamics().record(cmd, forces);
      mark(Pass::Dynamics);
      engine::computeToCompute(cmd);
      formation.recordFrames(cmd, timer);
      // Imitators, fuzziness, render points, collision. The roots never move: keepRestLengths()
      // placed every strand's when the frame was built.
      formation.recordStrands(cmd, timer, false);
    } else {
      formation.record(cmd, timer); // the hairstyle at rest
    }
  }
}

std::vector<Pass> Frame::passes(std::uint64_t frame) const {
  const float seconds = secondsAt(frame);
  std::vector<Pass> out;
  for (const Batch& b : mBatches) {
    const auto field = [&](const ForceFieldPass& pass) {
      if (pass.acts(seconds)) out.push_back(Pass::ForceField);
    };
    if (const KeyFramePlayer* player = b.player.get()) {
      if (const KeyFramePlayer::Hybrid* hybrid = player->hybridPasses()) field(hybrid->field);
      out.push_back(Pass::KeyFrames);
      if (player->hybrid()) out.push_back(Pass::Dynamics);
      b.formation->appendPasses(out, !player->hybrid(), true);
    } else if (b.simulation) {
      field(b.simulation->field());
      out.push_back(Pass::Dynamics);
      b.formation->appendPasses(out, true, false);
    } else {
      b.formation->appendPasses(out, true, true);
    }
  }
  return out;
}

std::uint32_t Frame::timerSlots(std::uint32_t extra) const {
  // Frame 0 records the most, but for the force field, which may act only later.
  std::uint32_t fields = 0;
  for (const Batch& b : mBatches) fields += b.simulation || (b.player && b.player->hybrid()) ? 1 : 0;
  return static_cast<std::uint32_t>(passes(0).size()) + fields + 1 + extra;
}

float Frame::secondsAt(std::uint64_t frame) const {
  return static_cast<float>(static_cast<double>(frame) * mFrameSeconds);
}

bool Frame::holds(std::uint64_t frame, std::uint64_t previous) const {
  if (mMotion != Motion::KeyFrames || hybrid()) return false;
  const std::uint64_t end = mTimeline->keyStarts.back();
  return frame == previous || (frame >= end && previous >= end);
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
