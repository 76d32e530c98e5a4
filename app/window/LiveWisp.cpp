#include "LiveWisp.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "Barriers.h"
#include "Context.h"
#include "HeadDistanceField.h"
#include "ScalpPatch.h"

namespace hs::app {

namespace {

constexpr VkDeviceSize kWispBytes = sizeof(gpu::WispGpu);
constexpr VkDeviceSize kControlPointBytes = VkDeviceSize{gpu::kMaxControlPoints} * sizeof(gpu::ControlPointGpu);

compute::HairLayout packOne(const compute::CapturedWisp& wisp, const compute::WispStyle& style,
                            const compute::FormationSettings& settings) {
  const compute::WispInput input{&wisp, style};
  return compute::buildHairLayout(std::span<const compute::WispInput>(&input, 1), settings);
}

// Room for a skeleton of kMaxControlPoints points in every buffer whose size follows its length.
compute::HairCapacity capacityFor(std::uint32_t strands, const compute::FormationSettings& settings) {
  const std::uint32_t points = gpu::kMaxControlPoints;
  return {points, strands * points, strands * ((points - 1) * settings.samplesPerSegment + 1)};
}

} // namespace

LiveWisp::LiveWisp(const engine::Context& context, const compute::ScalpPatch& patch,
                   const compute::HeadDistanceField& head, float collisionMargin,
                   const compute::FormationSettings& settings, const compute::CapturedWisp& first,
                   const compute::WispStyle& style)
    : mContext(context), mSettings(settings), mStrandCount(style.strandCount), mLayout(packOne(first, style, settings)),
      mHead(context, head),
      mFormation(context, mLayout, patch, &mHead, collisionMargin, capacityFor(style.strandCount, settings)),
      mStaging(context, kWispBytes + kControlPointBytes + VkDeviceSize{mStrandCount} * sizeof(gpu::StrandGpu),
               VK_BUFFER_USAGE_TRANSFER_SRC_BIT, engine::MemoryIntent::Upload, "live wisp staging") {
  // The constructor uploaded the first layout already; nothing is staged.
}

void LiveWisp::update(const compute::CapturedWisp& wisp, const compute::WispStyle& style) {
  if (style.strandCount != mStrandCount)
    throw std::invalid_argument("live wisp: made for " + std::to_string(mStrandCount) + " strands, given " +
                                std::to_string(style.strandCount));
  mLayout = packOne(wisp, style, mSettings);
  stage();
}

void LiveWisp::stage() {
  mStaging.write(mLayout.wisps.data(), kWispBytes, 0);
  mStaging.write(mLayout.controlPoints.data(), mLayout.controlPoints.size() * sizeof(gpu::ControlPointGpu),
                 kWispBytes);
  mStaging.write(mLayout.strands.data(), mLayout.strands.size() * sizeof(gpu::StrandGpu),
                 kWispBytes + kControlPointBytes);
  mStaged = true;
}

void LiveWisp::record(VkCommandBuffer cmd, engine::GpuTimer* timer) {
  if (mStaged) {
    const compute::HairBuffers& b = mFormation.buffers();
    const VkBufferCopy wisp{0, 0, kWispBytes};
    const VkBufferCopy points{kWispBytes, 0, mLayout.controlPoints.size() * sizeof(gpu::ControlPointGpu)};
    const VkBufferCopy strands{kWispBytes + kControlPointBytes, 0, mLayout.strands.size() * sizeof(gpu::StrandGpu)};
    vkCmdCopyBuffer(cmd, mStaging.handle(), b.wisps.handle(), 1, &wisp);
    vkCmdCopyBuffer(cmd, mStaging.handle(), b.controlPoints.handle(), 1, &points);
    vkCmdCopyBuffer(cmd, mStaging.handle(), b.strands.handle(), 1, &strands);
    engine::transferToCompute(cmd);
    mStaged = false;
  }
  mFormation.record(cmd, nullptr);
  if (timer) timer->mark(cmd, "live wisp");
}

} // namespace hs::app
