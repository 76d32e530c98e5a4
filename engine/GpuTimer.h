// GPU timestamps around every pass of a recorded frame: begin() writes the first stamp, mark(name)
// one after each pass; after the submission has finished, passTimes() gives each pass's duration.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace hs::engine {

class Context;

struct PassTime {
  std::string name;
  double milliseconds = 0.0;
};

class GpuTimer {
public:
  GpuTimer(const Context& context, std::uint32_t maxPasses);
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  void begin(VkCommandBuffer cmd);
  void mark(VkCommandBuffer cmd, std::string name);
  // Waits for the results of the last recorded frame.
  std::vector<PassTime> passTimes() const;

private:
  const Context& mContext;
  VkQueryPool mPool = VK_NULL_HANDLE;
  std::uint32_t mCapacity = 0;
  std::vector<std::string> mNames;
};

} // namespace hs::engine
