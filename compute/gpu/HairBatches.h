// A hairstyle of any size on a device whose storage bindings are bounded (lavapipe: 128 MiB, one
// binding holds 262,144 strands of 32 control points at most): the wisps are split into batches of
// consecutive whole wisps, each within the binding limit, and each batch gets its own HairBuffers,
// WispFormation and Simulation. recordFrame() records every batch's passes into the caller's one
// command buffer; batches share nothing they write, so no barrier is needed between them, and a
// pass's GPU time is the sum of its timestamps over the batches.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "HairLayout.h"
#include "PhysicsModel.h"
#include "PreparedScene.h"

namespace hs::engine {
class Context;
class GpuTimer;
} // namespace hs::engine

namespace hs::compute {

struct HeadDistanceBuffers;
class Simulation;
class WispFormation;

struct WispRange {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

// The wisps [range.first, +count) of `layout` as a layout of their own, every offset rebased; the
// strands keep their data bit for bit (seeds, thickness scales), so each kernel computes exactly
// the same values in a slice as in the whole.
HairLayout sliceLayout(const HairLayout& layout, WispRange range);
// The same wisps' part of a physics model (masses and rest data are indexed like control points,
// root frames like wisps).
PhysicsModel sliceModel(const PhysicsModel& model, const HairLayout& layout, WispRange range);

// Consecutive ranges of whole wisps such that no buffer of any range exceeds `maxBindingBytes`:
// render points, strand points, roots, frames and (for full strands, where every strand point
// becomes a mass) the dynamics' rest data. Throws std::invalid_argument naming the wisp if a single
// wisp does not fit.
std::vector<WispRange> partitionWisps(const HairLayout& layout, std::uint64_t maxBindingBytes, bool fullStrands);

class HairBatches {
public:
  struct Batch {
    PreparedScene scene; // its wisps and layout (one wisp per strand in full-strand mode); no head
    std::unique_ptr<WispFormation> formation;
    std::unique_ptr<Simulation> simulation;
  };

  // Splits `prepared` (its head is lent to each batch while it is built and given back) by
  // `maxBindingBytes` (0: the device's maxStorageBufferRange). With scene.physics.fullStrands each
  // batch is expanded to one wisp per strand (expandToFullStrands) after the split. `head` and
  // `prepared` must outlive this object.
  HairBatches(const engine::Context& context, PreparedScene& prepared, const Scene& scene,
              const HeadDistanceBuffers& head, float renderMargin, std::uint64_t maxBindingBytes = 0);
  ~HairBatches();
  HairBatches(const HairBatches&) = delete;
  HairBatches& operator=(const HairBatches&) = delete;

  // Physics frame `frame` of every batch (Simulation::recordFrame), batch after batch.
  void recordFrame(VkCommandBuffer cmd, engine::GpuTimer* timer, std::uint32_t frame) const;
  // Timestamps one frame records (for sizing a GpuTimer).
  std::uint32_t passesPerFrame() const;

  const std::vector<Batch>& batches() const { return mBatches; }
  std::uint64_t strandCount() const;
  std::uint64_t strandPointCount() const;
  std::uint64_t renderPointCount() const;
  std::uint64_t massCount() const;
  // Bytes of device memory held by every batch's buffers.
  std::uint64_t deviceBytes() const;

private:
  std::vector<Batch> mBatches;
};

} // namespace hs::compute
