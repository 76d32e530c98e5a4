#include "DeviceChoice.h"

#include "Context.h"

namespace hs::app {

engine::Context makeContext(const DeviceOptions& device) {
  engine::ContextOptions options;
  options.deviceFilter = device.device;
  options.deviceFilterSource = "--device";
  options.validation = device.validation;
  return engine::Context(options);
}

} // namespace hs::app
