// How a command chooses its Vulkan device: a name substring (--device, else $HAIRSKETCH_DEVICE,
// else the best device) and whether the validation layer is on.
#pragma once

#include <string>

namespace hs::engine {
class Context;
}

namespace hs::app {

struct DeviceOptions {
  std::string device; // name substring; empty: $HAIRSKETCH_DEVICE or the best device
  bool validation = false;
};

engine::Context makeContext(const DeviceOptions& device);

} // namespace hs::app
