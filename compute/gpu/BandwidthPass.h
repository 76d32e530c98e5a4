// The bandwidth floor of the device (bandwidth_copy.comp): copies one buffer of vec4 into another,
// so a timed dispatch says how many bytes a second the device's memory moves when nothing but
// memory limits a kernel. The benchmark sets every pass's compulsory traffic against it.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "Buffer.h"
#include "ComputePipeline.h"
#include "DescriptorSet.h"

namespace hs::compute {

class BandwidthPass {
public:
  // Two buffers of `bytes` each (rounded down to whole vec4; at most one storage binding). The
  // source is filled with a known pattern.
  BandwidthPass(const engine::Context& context, std::uint64_t bytes);

  // One copy of the whole source into the destination.
  void record(VkCommandBuffer cmd) const;
  // Bytes one record() moves: every element read once and written once.
  std::uint64_t bytesMoved() const { return 2 * std::uint64_t{mCount} * 16u; }
  std::uint32_t elementCount() const { return mCount; }
  const engine::Buffer& source() const { return mSource; }
  const engine::Buffer& destination() const { return mDestination; }

private:
  std::uint32_t mCount;
  engine::Buffer mSource;
  engine::Buffer mDestination;
  engine::ComputePipeline mPipeline;
  engine::DescriptorSet mSet;
};

} // namespace hs::compute
