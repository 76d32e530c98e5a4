// How a command chooses and uses its Vulkan device: a name substring (--device, else
// $HAIRSKETCH_DEVICE, else the best device), whether the validation layer is on, and the most bytes
// one storage binding of hair may hold (--max-binding-mib: hair past it is drawn in batches).
#pragma once

#include <cstdint>
#include <string>

namespace hs::engine {
class Context;
}

namespace hs::app {

struct DeviceOptions {
  std::string device; // name substring; empty: $HAIRSKETCH_DEVICE or the best device
  bool validation = false;
  std::uint32_t maxBindingMiB = 0; // 0: the device's maxStorageBufferRange
  // maxBindingMiB in bytes; 0 for the device's limit.
  std::uint64_t maxBindingBytes() const { return std::uint64_t{maxBindingMiB} << 20; }
};

engine::Context makeContext(const DeviceOptions& device);

} // namespace hs::app
