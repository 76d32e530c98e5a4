// A HID report descriptor, parsed into the fields of each report (HID 1.11, §6.2.2): where every
// value sits in a report (bit offset and size), what it means (usage page and usage) and how to
// read it (logical and physical range, unit, sign). The tablet backends hand the descriptor they
// read from the device to this parser, so no device's layout is hard-coded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace hs::app::input {

// A malformed descriptor; offset() is the byte offset of the item at fault.
class HidDescriptorError : public std::runtime_error {
public:
  HidDescriptorError(std::size_t offset, const std::string& what);
  std::size_t offset() const { return mOffset; }

private:
  std::size_t mOffset;
};

// One value of a report (a Variable item's element), or one Array item (count slots of bitSize bits
// that each hold an index into `usages`). Constant items (padding) are kept with isConstant set.
struct HidField {
  uint32_t usagePage = 0;
  uint32_t usage = 0;           // 16-bit usage ID within usagePage; 0 for padding
  std::vector<uint32_t> usages; // Array items: (page << 16) | id for each index from logicalMin
  uint32_t bitOffset = 0;       // from the first bit after the report ID byte
  uint32_t bitSize = 0;
  uint32_t count = 1;           // 1 for variables; the number of slots for arrays
  int32_t logicalMin = 0;
  int32_t logicalMax = 0;
  int32_t physicalMin = 0;
  int32_t physicalMax = 0;
  uint32_t unit = 0;            // HID unit code (nibbles: system, length, mass, time, ...)
  int32_t unitExponent = 0;     // power of ten applied to physical values
  bool isSigned = false;        // logicalMin < 0: values are two's complement in bitSize bits
  bool isConstant = false;
  bool isArray = false;
  bool isRelative = false;
  uint32_t application = 0;     // (page << 16) | usage of the enclosing Application collection
  uint32_t collection = 0;      // (page << 16) | usage of the innermost enclosing collection

  // The value of this field (slot 0) in `data` (the report without its ID byte), sign-extended
  // when isSigned. The caller checks that data holds bitOffset + bitSize bits.
  int64_t read(std::span<const uint8_t> data) const;
};

struct HidReport {
  uint8_t id = 0;         // 0 when the descriptor uses no report IDs
  uint32_t bitLength = 0; // sum of the report's item sizes, without the ID byte
  std::vector<HidField> fields;

  // Bytes on the wire: the data rounded up to whole bytes, plus the ID byte when id != 0.
  std::size_t byteLength() const { return (bitLength + 7) / 8 + (id != 0 ? 1 : 0); }
};

struct HidDescriptor {
  bool usesReportIds = false;
  std::map<uint8_t, HidReport> inputs;
  std::map<uint8_t, HidReport> outputs;
  std::map<uint8_t, HidReport> features;
  std::size_t longItemsSkipped = 0;

  const HidReport* findInput(uint8_t id) const;
};

// Throws HidDescriptorError for a truncated item, an unknown item type, Pop without Push, a
// Report Size of 0 or over 32 bits, a Report ID of 0, an unbalanced End Collection or an
// unclosed collection, a main item with no report size, a usage range backwards or too long, more
// than 65,536 usages before one main item, or more than 65,536 fields (or 2^20 array usages) in all.
// Long items (prefix 0xFE) carry no standard meaning and are skipped.
HidDescriptor parseHidDescriptor(std::span<const uint8_t> bytes);

// The `bitSize` bits starting at `bitOffset` of `data`, least significant bit first (HID order);
// bitSize is 1..32 and the caller checks that data is long enough.
uint32_t extractBits(std::span<const uint8_t> data, uint32_t bitOffset, uint32_t bitSize);

// Two's complement sign extension of the low `bitSize` bits of `value`.
int64_t signExtend(uint32_t value, uint32_t bitSize);

} // namespace hs::app::input
