#include <stdexcept>
#include "Commands.h"
namespace hs::app { int runDemo(const DemoOptions&, const DeviceOptions&) { throw std::runtime_error("demo not built"); } }
