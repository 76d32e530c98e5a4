// Pen report decoding: picks the pen's fields out of each input report once, then reads them per
// report with range checks and the unit conversions documented in PenReport.h.
#include "PenReport.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace hs::app::input {

namespace {

constexpr uint32_t std32(uint32_t page, uint32_t usage) { return (page << 16) | usage; }

constexpr uint32_t kUnitDegrees = 0x14; // English rotation, angle^1
constexpr uint32_t kUnitRadians = 0x12; // SI rotation, angle^1
constexpr double kRadToDeg = 57.29577951308232;

double normalised(const HidField& f, int64_t v) {
  const double lo = f.logicalMin, hi = f.logicalMax;
  if (hi <= lo) return 0.0;
  return std::clamp((static_cast<double>(v) - lo) / (hi - lo), 0.0, 1.0);
}

double physicalExtent(const HidField& f) {
  return (static_cast<double>(f.physicalMax) - f.physicalMin) * std::pow(10.0, f.unitExponent);
}

bool isPowerOfTwo(uint64_t n) { return n != 0 && (n & (n - 1)) == 0; }

} // namespace

uint32_t standardUsage(uint32_t usagePage, uint32_t usage) {
  if (usagePage == kPageWacomVendor) {
    const uint32_t sub = (usage >> 8) & 0xFFu;
    const uint32_t id = usage & 0xFFu;
    if (sub == 0x00 || sub == kPageDigitizer) return std32(kPageDigitizer, id);
    if (sub == kPageGenericDesktop) return std32(kPageGenericDesktop, id);
  }
  return std32(usagePage, usage);
}

float tiltDegrees(const HidField& f, int64_t value) {
  double degrees = 0.0;
  const uint32_t unitCode = f.unit & 0xFFu; // system and angle nibbles; no other dimension
  const bool rotation = (f.unit & ~0xFFu) == 0 && (unitCode == kUnitDegrees || unitCode == kUnitRadians);
  if (rotation && f.logicalMax > f.logicalMin && f.physicalMax != f.physicalMin) {
    const double t = (static_cast<double>(value) - f.logicalMin) / (static_cast<double>(f.logicalMax) - f.logicalMin);
    const double physical = (f.physicalMin + t * (static_cast<double>(f.physicalMax) - f.physicalMin)) *
                            std::pow(10.0, f.unitExponent);
    degrees = unitCode == kUnitRadians ? physical * kRadToDeg : physical;
  } else {
    const double centre = f.isSigned ? 0.0 : std::floor((static_cast<double>(f.logicalMin) + f.logicalMax + 1.0) / 2.0);
    const double half = std::max(std::abs(f.logicalMax - centre), std::abs(f.logicalMin - centre));
    const double rel = static_cast<double>(value) - centre;
    degrees = half <= 90.0 ? rel : (half > 0.0 ? rel * 90.0 / half : 0.0);
  }
  return static_cast<float>(std::clamp(degrees, -90.0, 90.0));
}

PenReportDecoder::PenReportDecoder(const HidDescriptor& descriptor, WarningSink warn)
    : mUsesIds(descriptor.usesReportIds), mWarn(std::move(warn)) {
  std::string seen;
  for (const auto& [id, report] : descriptor.inputs) {
    Layout l;
    l.byteLength = report.byteLength();
    bool touch = false;
    for (const HidField& f : report.fields) {
      if (f.isConstant || f.isArray) continue;
      if (f.collection == kCollectionFinger || f.application == kApplicationTouchScreen ||
          f.application == kApplicationTouchPad)
        touch = true;
      auto take = [&f](std::optional<HidField>& slot) {
        if (!slot) slot = f; // a report with several contacts: the first is the pen
      };
      switch (standardUsage(f.usagePage, f.usage)) {
      case std32(kPageGenericDesktop, kUsageX): if (!f.isRelative) take(l.x); break;
      case std32(kPageGenericDesktop, kUsageY): if (!f.isRelative) take(l.y); break;
      case std32(kPageDigitizer, kUsageTipPressure): take(l.pressure); break;
      case std32(kPageDigitizer, kUsageXTilt): take(l.tiltX); break;
      case std32(kPageDigitizer, kUsageYTilt): take(l.tiltY); break;
      case std32(kPageDigitizer, kUsageInRange): take(l.inRange); break;
      case std32(kPageDigitizer, kUsageTipSwitch): take(l.tip); break;
      case std32(kPageDigitizer, kUsageBarrelSwitch): take(l.barrel); break;
      case std32(kPageDigitizer, kUsageEraser): take(l.eraser); break;
      case std32(kPageDigitizer, kUsageInvert): take(l.invert); break;
      default: break;
      }
    }
    const bool pen = !touch && l.x && l.y && (l.tip || l.inRange || l.pressure);
    if (pen) {
      if (mPens.empty()) {
        const bool sameUnit = l.x->unit == l.y->unit && l.x->unit != 0;
        const double w = sameUnit ? physicalExtent(*l.x) : static_cast<double>(l.x->logicalMax) - l.x->logicalMin;
        const double h = sameUnit ? physicalExtent(*l.y) : static_cast<double>(l.y->logicalMax) - l.y->logicalMin;
        mAspect = (w > 0.0 && h > 0.0) ? w / h : 1.0;
      }
      mPens.emplace(id, std::move(l));
    } else {
      mOtherLengths.emplace(id, report.byteLength());
      seen += (seen.empty() ? "" : ", ") + std::to_string(id);
    }
  }
  if (mPens.empty())
    throw std::runtime_error("HID report descriptor: no input report with a pen (absolute X and Y with a tip switch, "
                             "in-range bit or tip pressure); input reports seen: " +
                             (seen.empty() ? std::string("none") : seen));
}

std::vector<uint8_t> PenReportDecoder::penReportIds() const {
  std::vector<uint8_t> ids;
  for (const auto& entry : mPens) ids.push_back(entry.first);
  return ids;
}

void PenReportDecoder::warn(uint64_t count, const std::string& message) const {
  if (!isPowerOfTwo(count)) return;
  const std::string line = message + " (" + std::to_string(count) + " so far)";
  if (mWarn) mWarn(line);
  else std::cerr << "tablet: " << line << '\n';
}

std::optional<PenSample> PenReportDecoder::decode(std::span<const uint8_t> report, double time) {
  uint8_t id = 0;
  if (mUsesIds) {
    if (report.empty()) {
      ++mDroppedShort;
      warn(mDroppedShort, "empty report dropped");
      return std::nullopt;
    }
    id = report[0];
  }
  const auto it = mPens.find(id);
  if (it == mPens.end()) {
    if (mOtherLengths.count(id) != 0) {
      ++mOther;
      return std::nullopt;
    }
    ++mUnknownIds;
    warn(mUnknownIds, "report with ID " + std::to_string(id) + ", which the descriptor does not declare, dropped");
    return std::nullopt;
  }
  const Layout& l = it->second;
  if (report.size() < l.byteLength) {
    ++mDroppedShort;
    warn(mDroppedShort, "report " + std::to_string(id) + " of " + std::to_string(report.size()) +
                            " bytes, descriptor says " + std::to_string(l.byteLength) + ", dropped");
    return std::nullopt;
  }
  const std::span<const uint8_t> data = report.subspan(mUsesIds ? 1 : 0);
  auto flag = [&data](const std::optional<HidField>& f) { return f && f->read(data) != 0; };

  PenSample s;
  s.time = time;
  s.tip = flag(l.tip);
  s.barrel = flag(l.barrel);
  s.eraser = flag(l.eraser) || flag(l.invert);
  s.x = normalised(*l.x, l.x->read(data));
  s.y = normalised(*l.y, l.y->read(data));
  if (l.pressure) s.pressure = static_cast<float>(normalised(*l.pressure, l.pressure->read(data)));
  else s.pressure = s.tip ? 1.0f : 0.0f;
  if (!l.tip) s.tip = s.pressure > 0.0f;
  // Without an in-range bit the device sends pen reports only while it tracks the pen.
  s.inRange = l.inRange ? flag(l.inRange) : true;
  if (!s.inRange) { // positions and pressure of a pen out of range are not meaningful
    s.tip = false;
    s.pressure = 0.0f;
  }
  if (l.tiltX) s.tiltX = tiltDegrees(*l.tiltX, l.tiltX->read(data));
  if (l.tiltY) s.tiltY = tiltDegrees(*l.tiltY, l.tiltY->read(data));
  ++mDecoded;
  return s;
}

} // namespace hs::app::input
