// `hairsketch export --format usd --frames N`: simulates frames 0 .. N-1 from rest and writes them
// as one USD layer with time samples.
#pragma once

#include "Commands.h"

namespace hs::app {

int runUsdAnimationExport(const ExportOptions& options, const DeviceOptions& device);

} // namespace hs::app
