// What every tablet backend shares: the full-reporting mode switch and logging.
#include "TabletDevice.h"

#include <iostream>

namespace hs::app::input {

namespace {

constexpr uint8_t kWacomModeReportId = 2;
constexpr uint8_t kWacomTabletMode = 2;

} // namespace

void logTablet(const WarningSink& log, const std::string& message) {
  if (log) log(message);
  else std::cerr << "tablet: " << message << '\n';
}

std::optional<std::vector<uint8_t>> fullReportingRequest(uint16_t vendorId, const HidDescriptor& descriptor) {
  if (vendorId != kVendorWacom) return std::nullopt;
  const auto it = descriptor.features.find(kWacomModeReportId);
  if (it == descriptor.features.end() || it->second.bitLength < 8) return std::nullopt;
  std::vector<uint8_t> bytes(it->second.byteLength(), 0);
  bytes[0] = kWacomModeReportId;
  bytes[1] = kWacomTabletMode;
  return bytes;
}

ModeSwitch switchToFullReporting(
    uint16_t vendorId, const HidDescriptor& descriptor,
    const std::function<std::optional<std::string>(std::span<const uint8_t>)>& sendFeature, const WarningSink& log) {
  const std::optional<std::vector<uint8_t>> request = fullReportingRequest(vendorId, descriptor);
  if (!request) return ModeSwitch::NotNeeded;
  if (const std::optional<std::string> error = sendFeature(*request)) {
    logTablet(log, "the tablet refused the switch to full reporting (" + *error +
                       "); reading the reports it sends as its descriptor describes them");
    return ModeSwitch::Refused;
  }
  logTablet(log, "switched the tablet to full reporting (feature report 2, mode 2)");
  return ModeSwitch::Switched;
}

} // namespace hs::app::input
