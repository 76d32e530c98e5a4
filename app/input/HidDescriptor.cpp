// HID report descriptor parser: a walk over short items that keeps the global state (with its
// Push/Pop stack), the local state (cleared after every main item) and the collection stack, and
// lays every Input, Output and Feature item out in its report.
#include "HidDescriptor.h"

#include <algorithm>
#include <cstdio>
#include <optional>

namespace hs::app::input {

namespace {

constexpr uint32_t kMaxReportBits = 8 * 4096;    // a report larger than this is certainly malformed
constexpr uint32_t kMaxReportCount = 4096;
constexpr uint32_t kMaxUsageRange = 65536;
constexpr std::size_t kMaxPushDepth = 32;
// A one-byte main item lays out up to kMaxReportCount fields and a five-byte usage range adds
// 65,536 usages, so without a bound on what is kept a descriptor of a few kilobytes would take
// gigabytes. Real tablets declare a few hundred fields.
constexpr std::size_t kMaxLocalUsages = 65536; // before one main item
constexpr std::size_t kMaxFields = 65536;      // in all reports together
constexpr std::size_t kMaxStoredUsages = 1u << 20; // kept by all array fields together

enum class ItemType : uint8_t { Main = 0, Global = 1, Local = 2, Reserved = 3 };

// Main item tags.
constexpr uint8_t kInput = 0x8, kOutput = 0x9, kCollection = 0xA, kFeature = 0xB, kEndCollection = 0xC;
// Global item tags.
constexpr uint8_t kUsagePage = 0x0, kLogicalMin = 0x1, kLogicalMax = 0x2, kPhysicalMin = 0x3,
                  kPhysicalMax = 0x4, kUnitExponent = 0x5, kUnit = 0x6, kReportSize = 0x7,
                  kReportId = 0x8, kReportCount = 0x9, kPush = 0xA, kPop = 0xB;
// Local item tags.
constexpr uint8_t kUsage = 0x0, kUsageMin = 0x1, kUsageMax = 0x2;

// Main item data bits (Input/Output/Feature).
constexpr uint32_t kFlagConstant = 1u << 0, kFlagVariable = 1u << 1, kFlagRelative = 1u << 2;

constexpr uint8_t kLongItemPrefix = 0xFE;

struct Globals {
  uint32_t usagePage = 0;
  // Raw data and size of the range items: their sign depends on the logical minimum (see below).
  uint32_t logicalMinRaw = 0, logicalMaxRaw = 0, physicalMinRaw = 0, physicalMaxRaw = 0;
  uint32_t logicalMinSize = 0, logicalMaxSize = 0, physicalMinSize = 0, physicalMaxSize = 0;
  uint32_t unit = 0;
  int32_t unitExponent = 0;
  uint32_t reportSize = 0;
  uint32_t reportCount = 0;
  uint8_t reportId = 0;
};

// A usage as written: extended (4-byte, page in the high half) or an ID that takes the usage page
// current at the main item.
struct LocalUsage {
  uint32_t value;
  bool extended;
};

struct Locals {
  std::vector<LocalUsage> usages;
  std::optional<LocalUsage> usageMin;
  std::optional<LocalUsage> usageMax;
  std::size_t usageMinOffset = 0;
};

struct OpenCollection {
  uint32_t usage;
  uint8_t type;
  std::size_t offset;
};

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%X", v);
  return buf;
}

int32_t signedData(uint32_t raw, uint32_t size) {
  if (size == 0) return 0;
  return static_cast<int32_t>(signExtend(raw, 8 * size));
}

class Parser {
public:
  explicit Parser(std::span<const uint8_t> bytes) : mBytes(bytes) {}

  HidDescriptor run() {
    std::size_t pos = 0;
    while (pos < mBytes.size()) {
      const std::size_t itemOffset = pos;
      const uint8_t prefix = mBytes[pos];
      if (prefix == kLongItemPrefix) {
        if (pos + 3 > mBytes.size())
          throw HidDescriptorError(itemOffset, "long item header truncated (needs 3 bytes, " +
                                                   std::to_string(mBytes.size() - pos) + " left)");
        const std::size_t dataSize = mBytes[pos + 1];
        if (pos + 3 + dataSize > mBytes.size())
          throw HidDescriptorError(itemOffset, "long item truncated (declares " + std::to_string(dataSize) +
                                                   " data bytes, " + std::to_string(mBytes.size() - pos - 3) +
                                                   " left)");
        pos += 3 + dataSize;
        ++mResult.longItemsSkipped;
        continue;
      }
      const uint32_t sizeCode = prefix & 0x3u;
      const uint32_t size = sizeCode == 3 ? 4 : sizeCode;
      const auto type = static_cast<ItemType>((prefix >> 2) & 0x3u);
      const auto tag = static_cast<uint8_t>(prefix >> 4);
      if (pos + 1 + size > mBytes.size())
        throw HidDescriptorError(itemOffset, "item " + hex(prefix) + " truncated (declares " + std::to_string(size) +
                                                 " data bytes, " + std::to_string(mBytes.size() - pos - 1) +
                                                 " left)");
      uint32_t data = 0;
      for (uint32_t i = 0; i < size; ++i) data |= static_cast<uint32_t>(mBytes[pos + 1 + i]) << (8 * i);
      pos += 1 + size;

      switch (type) {
      case ItemType::Main: mainItem(itemOffset, tag, data); break;
      case ItemType::Global: globalItem(itemOffset, tag, data, size); break;
      case ItemType::Local: localItem(itemOffset, tag, data, size); break;
      case ItemType::Reserved:
        throw HidDescriptorError(itemOffset, "item " + hex(prefix) + " has the reserved type 3");
      }
    }
    if (!mCollections.empty())
      throw HidDescriptorError(mCollections.back().offset, "collection opened here is never closed");
    if (mResult.usesReportIds && mFieldsWithoutId)
      throw HidDescriptorError(mFirstFieldWithoutId,
                               "main item before the first Report ID in a descriptor that uses report IDs");
    return std::move(mResult);
  }

private:
  void globalItem(std::size_t offset, uint8_t tag, uint32_t data, uint32_t size) {
    switch (tag) {
    case kUsagePage: mGlobals.usagePage = data & 0xFFFFu; break;
    case kLogicalMin: mGlobals.logicalMinRaw = data; mGlobals.logicalMinSize = size; break;
    case kLogicalMax: mGlobals.logicalMaxRaw = data; mGlobals.logicalMaxSize = size; break;
    case kPhysicalMin: mGlobals.physicalMinRaw = data; mGlobals.physicalMinSize = size; break;
    case kPhysicalMax: mGlobals.physicalMaxRaw = data; mGlobals.physicalMaxSize = size; break;
    case kUnitExponent:
      // HID 1.11 writes the exponent as a 4-bit two's complement nibble; some devices write a full
      // signed byte instead. A value that fits a nibble is read as one.
      mGlobals.unitExponent = (data & ~0xFu) == 0 ? static_cast<int32_t>(signExtend(data, 4)) : signedData(data, size);
      break;
    case kUnit: mGlobals.unit = data; break;
    case kReportSize:
      if (data == 0 || data > 32)
        throw HidDescriptorError(offset, "Report Size " + std::to_string(data) + " (expected 1..32 bits)");
      mGlobals.reportSize = data;
      break;
    case kReportId:
      if (data == 0 || data > 255)
        throw HidDescriptorError(offset, "Report ID " + std::to_string(data) + " (expected 1..255)");
      mGlobals.reportId = static_cast<uint8_t>(data);
      mResult.usesReportIds = true;
      break;
    case kReportCount:
      if (data > kMaxReportCount)
        throw HidDescriptorError(offset, "Report Count " + std::to_string(data) + " (at most " +
                                             std::to_string(kMaxReportCount) + ")");
      mGlobals.reportCount = data;
      break;
    case kPush:
      if (mStack.size() >= kMaxPushDepth)
        throw HidDescriptorError(offset, "Push nested deeper than " + std::to_string(kMaxPushDepth));
      mStack.push_back(mGlobals);
      break;
    case kPop:
      if (mStack.empty()) throw HidDescriptorError(offset, "Pop without a matching Push");
      mGlobals = mStack.back();
      mStack.pop_back();
      break;
    default: throw HidDescriptorError(offset, "unknown global item tag " + hex(tag));
    }
  }

  void localItem(std::size_t offset, uint8_t tag, uint32_t data, uint32_t size) {
    const LocalUsage u{size == 4 ? data : (data & 0xFFFFu), size == 4};
    switch (tag) {
    case kUsage:
      if (mLocals.usages.size() >= kMaxLocalUsages) tooManyLocalUsages(offset);
      mLocals.usages.push_back(u);
      break;
    case kUsageMin: mLocals.usageMin = u; mLocals.usageMinOffset = offset; break;
    case kUsageMax:
      if (!mLocals.usageMin) throw HidDescriptorError(offset, "Usage Maximum without a Usage Minimum before it");
      mLocals.usageMax = u;
      appendUsageRange(offset);
      break;
    default: break; // designators, strings and delimiters do not change the layout
    }
  }

  [[noreturn]] static void tooManyLocalUsages(std::size_t offset) {
    throw HidDescriptorError(offset, "more than " + std::to_string(kMaxLocalUsages) + " usages before one main item");
  }

  uint32_t resolve(const LocalUsage& u) const { return u.extended ? u.value : (mGlobals.usagePage << 16) | u.value; }

  void appendUsageRange(std::size_t offset) {
    const LocalUsage lo = *mLocals.usageMin;
    const LocalUsage hi = *mLocals.usageMax;
    const uint32_t a = resolve(lo), b = resolve(hi);
    if ((a >> 16) != (b >> 16))
      throw HidDescriptorError(offset, "usage range " + hex(a) + ".." + hex(b) + " spans two usage pages");
    if (b < a) throw HidDescriptorError(offset, "usage range " + hex(a) + ".." + hex(b) + " is backwards");
    if (b - a >= kMaxUsageRange) throw HidDescriptorError(offset, "usage range " + hex(a) + ".." + hex(b) + " too long");
    if (mLocals.usages.size() + (b - a + 1) > kMaxLocalUsages) tooManyLocalUsages(offset);
    // Ranges written with 16-bit IDs take the usage page at the main item, like single usages.
    const bool extended = lo.extended || hi.extended;
    for (uint32_t v = a; v <= b; ++v) mLocals.usages.push_back({extended ? v : (v & 0xFFFFu), extended});
    mLocals.usageMin.reset();
    mLocals.usageMax.reset();
  }

  void mainItem(std::size_t offset, uint8_t tag, uint32_t data) {
    switch (tag) {
    case kInput: layOut(offset, data, mResult.inputs); break;
    case kOutput: layOut(offset, data, mResult.outputs); break;
    case kFeature: layOut(offset, data, mResult.features); break;
    case kCollection: {
      const uint32_t usage = mLocals.usages.empty() ? 0 : resolve(mLocals.usages.front());
      mCollections.push_back({usage, static_cast<uint8_t>(data & 0xFFu), offset});
      break;
    }
    case kEndCollection:
      if (mCollections.empty()) throw HidDescriptorError(offset, "End Collection without an open collection");
      mCollections.pop_back();
      break;
    default: throw HidDescriptorError(offset, "unknown main item tag " + hex(tag));
    }
    mLocals = Locals{};
  }

  void layOut(std::size_t offset, uint32_t flags, std::map<uint8_t, HidReport>& reports) {
    if (mLocals.usageMin)
      throw HidDescriptorError(mLocals.usageMinOffset, "Usage Minimum without a Usage Maximum");
    if (mGlobals.reportSize == 0)
      throw HidDescriptorError(offset, "main item before any Report Size");
    if (mGlobals.reportId == 0 && !mFieldsWithoutId) {
      mFieldsWithoutId = true;
      mFirstFieldWithoutId = offset;
    }
    HidReport& report = reports[mGlobals.reportId];
    report.id = mGlobals.reportId;
    const uint32_t bits = mGlobals.reportSize * mGlobals.reportCount;
    if (report.bitLength + bits > kMaxReportBits)
      throw HidDescriptorError(offset, "report " + std::to_string(report.id) + " longer than " +
                                           std::to_string(kMaxReportBits / 8) + " bytes");

    HidField base;
    base.bitSize = mGlobals.reportSize;
    base.logicalMin = signedData(mGlobals.logicalMinRaw, mGlobals.logicalMinSize);
    // A maximum is read as signed only when the minimum is negative: descriptors commonly write
    // 0..255 as `15 00 25 FF`, where FF would otherwise read as -1.
    base.logicalMax = base.logicalMin < 0 ? signedData(mGlobals.logicalMaxRaw, mGlobals.logicalMaxSize)
                                          : static_cast<int32_t>(mGlobals.logicalMaxRaw);
    base.physicalMin = signedData(mGlobals.physicalMinRaw, mGlobals.physicalMinSize);
    base.physicalMax = base.physicalMin < 0 ? signedData(mGlobals.physicalMaxRaw, mGlobals.physicalMaxSize)
                                            : static_cast<int32_t>(mGlobals.physicalMaxRaw);
    if (base.physicalMin == 0 && base.physicalMax == 0) { // HID: no physical range means the logical one
      base.physicalMin = base.logicalMin;
      base.physicalMax = base.logicalMax;
    }
    base.unit = mGlobals.unit;
    base.unitExponent = mGlobals.unitExponent;
    base.isSigned = base.logicalMin < 0;
    base.isConstant = (flags & kFlagConstant) != 0;
    base.isArray = (flags & kFlagVariable) == 0;
    base.isRelative = (flags & kFlagRelative) != 0;
    for (const OpenCollection& c : mCollections)
      if (c.type == 1) { // Application
        base.application = c.usage;
        break;
      }
    base.collection = mCollections.empty() ? 0 : mCollections.back().usage;

    std::vector<uint32_t> usages;
    usages.reserve(mLocals.usages.size());
    for (const LocalUsage& u : mLocals.usages) usages.push_back(resolve(u));

    const bool array = base.isArray && !base.isConstant;
    const std::size_t newFields = mGlobals.reportCount == 0 ? 0 : array ? 1 : mGlobals.reportCount;
    if (mFieldCount + newFields > kMaxFields)
      throw HidDescriptorError(offset, "more than " + std::to_string(kMaxFields) +
                                           " fields in all reports together (Input, Output and Feature)");
    if (array && mGlobals.reportCount > 0 && mStoredUsages + usages.size() > kMaxStoredUsages)
      throw HidDescriptorError(offset, "more than " + std::to_string(kMaxStoredUsages) +
                                           " usages in all array items together");
    mFieldCount += newFields;
    if (mGlobals.reportCount > 0) {
      if (array) {
        mStoredUsages += usages.size();
        HidField f = base;
        f.bitOffset = report.bitLength;
        f.count = mGlobals.reportCount;
        f.usages = usages;
        if (!usages.empty()) {
          f.usagePage = usages.front() >> 16;
          f.usage = usages.front() & 0xFFFFu;
        }
        report.fields.push_back(std::move(f));
      } else {
        for (uint32_t i = 0; i < mGlobals.reportCount; ++i) {
          HidField f = base;
          f.bitOffset = report.bitLength + i * mGlobals.reportSize;
          if (!usages.empty()) { // the last usage repeats for the remaining elements
            const uint32_t u = usages[std::min<std::size_t>(i, usages.size() - 1)];
            f.usagePage = u >> 16;
            f.usage = u & 0xFFFFu;
          }
          report.fields.push_back(std::move(f));
        }
      }
    }
    report.bitLength += bits;
  }

  std::span<const uint8_t> mBytes;
  HidDescriptor mResult;
  Globals mGlobals;
  std::vector<Globals> mStack;
  Locals mLocals;
  std::vector<OpenCollection> mCollections;
  bool mFieldsWithoutId = false;
  std::size_t mFirstFieldWithoutId = 0;
  std::size_t mFieldCount = 0;
  std::size_t mStoredUsages = 0;
};

} // namespace

HidDescriptorError::HidDescriptorError(std::size_t offset, const std::string& what)
    : std::runtime_error("HID report descriptor, byte " + std::to_string(offset) + ": " + what), mOffset(offset) {}

const HidReport* HidDescriptor::findInput(uint8_t id) const {
  const auto it = inputs.find(id);
  return it == inputs.end() ? nullptr : &it->second;
}

HidDescriptor parseHidDescriptor(std::span<const uint8_t> bytes) { return Parser(bytes).run(); }

uint32_t extractBits(std::span<const uint8_t> data, uint32_t bitOffset, uint32_t bitSize) {
  uint64_t acc = 0;
  const uint32_t firstByte = bitOffset / 8;
  const uint32_t shift = bitOffset % 8;
  const uint32_t bytes = (shift + bitSize + 7) / 8; // at most 5 for 32 bits
  for (uint32_t i = 0; i < bytes; ++i) acc |= static_cast<uint64_t>(data[firstByte + i]) << (8 * i);
  acc >>= shift;
  const uint64_t mask = bitSize >= 32 ? 0xFFFFFFFFull : ((1ull << bitSize) - 1);
  return static_cast<uint32_t>(acc & mask);
}

int64_t signExtend(uint32_t value, uint32_t bitSize) {
  if (bitSize == 0) return 0;
  if (bitSize >= 32) return static_cast<int32_t>(value);
  const uint32_t sign = 1u << (bitSize - 1);
  const uint32_t low = value & ((1u << bitSize) - 1);
  return static_cast<int64_t>(low ^ sign) - static_cast<int64_t>(sign);
}

int64_t HidField::read(std::span<const uint8_t> data) const {
  const uint32_t raw = extractBits(data, bitOffset, bitSize);
  return isSigned ? signExtend(raw, bitSize) : static_cast<int64_t>(raw);
}

} // namespace hs::app::input
