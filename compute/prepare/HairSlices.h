// A hairstyle cut into consecutive ranges of whole wisps, each a hairstyle of its own: on a device
// whose storage bindings are bounded (lavapipe: 128 MiB, one binding holds 262,144 strands of 32
// control points at most), every range stays within the limit and is formed, simulated or played
// as its own batch (compute/gpu/Frame.h). A slice keeps every per-wisp value bit for bit (seeds,
// thickness scales, key-frame nodes and seeds), so every kernel computes exactly the same values in
// a slice as in the whole.
#pragma once

#include <cstdint>
#include <vector>

#include "HairLayout.h"
#include "KeyFrameTimeline.h"
#include "PhysicsModel.h"

namespace hs::compute {

struct WispRange {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

// The wisps [range.first, +count) of `layout` as a layout of their own, every offset rebased; the
// strands keep their data bit for bit (seeds, thickness scales), so each kernel computes exactly
// the same values in a slice as in the whole.
HairLayout sliceLayout(const HairLayout& layout, WispRange range);
// The same wisps' tracks of a key-frame timeline (one track per wisp of `layout`): their nodes at
// every key and their transitions, node offsets rebased.
KeyFrameTimeline sliceTimeline(const KeyFrameTimeline& timeline, const HairLayout& layout, WispRange range);
// The same wisps' part of a physics model (masses and rest data are indexed like control points,
// root frames like wisps).
PhysicsModel sliceModel(const PhysicsModel& model, const HairLayout& layout, WispRange range);

// Consecutive ranges of whole wisps such that no buffer of any range exceeds `maxBindingBytes`:
// render points, strand points, roots, frames and (for full strands, where every strand point
// becomes a mass) the dynamics' rest data. Throws std::invalid_argument naming the wisp if a single
// wisp does not fit.
std::vector<WispRange> partitionWisps(const HairLayout& layout, std::uint64_t maxBindingBytes, bool fullStrands);

} // namespace hs::compute
