#include "GpuTimer.h"

#include <stdexcept>

#include "Barriers.h"
#include "Context.h"
#include "VulkanCheck.h"

namespace hs::engine {

GpuTimer::GpuTimer(const Context& context, std::uint32_t maxPasses) : mContext(context), mCapacity(maxPasses + 1) {
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = mCapacity;
  HS_VK(vkCreateQueryPool(context.device(), &info, nullptr, &mPool));
}

GpuTimer::~GpuTimer() { vkDestroyQueryPool(mContext.device(), mPool, nullptr); }

void GpuTimer::begin(VkCommandBuffer cmd) {
  mNames.clear();
  vkCmdResetQueryPool(cmd, mPool, 0, mCapacity);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, 0);
  // The first pass starts after the first stamp. Without this barrier, lavapipe was seen to write
  // the stamp after a first pass that is a dispatch before that dispatch had run (once a render had
  // run in the same process), which handed the dispatch's time to the second pass.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                VK_ACCESS_2_NONE);
}

void GpuTimer::mark(VkCommandBuffer cmd, std::string name) {
  if (mNames.size() + 1 >= mCapacity) throw std::logic_error("GpuTimer: more passes than it was created for");
  mNames.push_back(std::move(name));
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, mPool, static_cast<std::uint32_t>(mNames.size()));
}

std::vector<PassTime> GpuTimer::passTimes() const {
  std::vector<PassTime> out;
  if (mNames.empty()) return out;
  std::vector<std::uint64_t> stamps(mNames.size() + 1);
  HS_VK(vkGetQueryPoolResults(mContext.device(), mPool, 0, static_cast<std::uint32_t>(stamps.size()),
                              stamps.size() * sizeof(std::uint64_t), stamps.data(), sizeof(std::uint64_t),
                              VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  const double period = static_cast<double>(mContext.limits().timestampPeriod) * 1e-6; // ns -> ms
  for (std::size_t i = 0; i < mNames.size(); ++i)
    out.push_back({mNames[i], static_cast<double>(stamps[i + 1] - stamps[i]) * period});
  return out;
}

} // namespace hs::engine
