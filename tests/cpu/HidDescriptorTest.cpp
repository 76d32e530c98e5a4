// HidDescriptor: the project's own descriptors lay out as worked out by hand; bit extraction over
// byte boundaries and odd sizes; malformed descriptors fail naming the item's byte offset.
#include <gtest/gtest.h>

#include <string>

#include "HidDescriptor.h"
#include "HidTestDescriptors.h"

using namespace hs::app::input;
using namespace hs::test;

namespace {

const HidField& fieldAt(const HidReport& r, uint32_t bitOffset) {
  for (const HidField& f : r.fields)
    if (f.bitOffset == bitOffset) return f;
  throw std::runtime_error("no field at bit " + std::to_string(bitOffset));
}

// The offset a HidDescriptorError names, or npos when parsing succeeds.
std::size_t errorOffset(const std::vector<uint8_t>& d, std::string* message = nullptr) {
  try {
    parseHidDescriptor(d);
  } catch (const HidDescriptorError& e) {
    if (message) *message = e.what();
    return e.offset();
  }
  return std::string::npos;
}

void append(std::vector<uint8_t>& d, std::initializer_list<uint8_t> bytes) { d.insert(d.end(), bytes); }

// Usage Page (Digitizer), Collection (Application) ... the start every malformed case builds on.
std::vector<uint8_t> openPen() { return {0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01}; }

} // namespace

TEST(HidDescriptor, GenericPenLayout) {
  const HidDescriptor d = parseHidDescriptor(kGenericPen);
  EXPECT_TRUE(d.usesReportIds);
  ASSERT_EQ(d.inputs.size(), 1u);
  const HidReport* r = d.findInput(generic::kReportId);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->byteLength(), generic::kDataBytes + 1);

  const HidField& tip = fieldAt(*r, generic::kTipBit);
  EXPECT_EQ(tip.usagePage, 0x0Du);
  EXPECT_EQ(tip.usage, 0x42u);
  EXPECT_EQ(tip.bitSize, 1u);
  EXPECT_EQ(tip.application, 0x000D0002u);
  EXPECT_EQ(tip.collection, 0x000D0020u);
  EXPECT_EQ(fieldAt(*r, generic::kInRangeBit).usage, 0x32u);
  EXPECT_TRUE(fieldAt(*r, generic::kInRangeBit + 1).isConstant);

  const HidField& x = fieldAt(*r, generic::kXBit);
  EXPECT_EQ(x.usagePage, 0x01u);
  EXPECT_EQ(x.usage, 0x30u);
  EXPECT_EQ(x.bitSize, generic::kXYSize);
  EXPECT_EQ(x.logicalMax, static_cast<int32_t>(generic::kXYMax)); // 26 FF FF read unsigned
  EXPECT_FALSE(x.isSigned);
  EXPECT_EQ(x.unit, 0x13u);
  EXPECT_EQ(x.unitExponent, -3);
  EXPECT_EQ(x.physicalMax, 10000);
  EXPECT_EQ(fieldAt(*r, generic::kYBit).physicalMax, 6250);

  const HidField& p = fieldAt(*r, generic::kPressureBit);
  EXPECT_EQ(p.usagePage, 0x0Du) << "the extended usage carries its own page";
  EXPECT_EQ(p.usage, 0x30u);
  EXPECT_EQ(p.bitSize, generic::kPressureSize);
  EXPECT_EQ(p.logicalMax, static_cast<int32_t>(generic::kPressureMax));

  const HidField& tx = fieldAt(*r, generic::kTiltXBit);
  EXPECT_EQ(tx.usagePage, 0x0Du) << "Pop restores the digitizer page";
  EXPECT_EQ(tx.usage, 0x3Du);
  EXPECT_EQ(tx.bitSize, generic::kTiltSize);
  EXPECT_TRUE(tx.isSigned);
  EXPECT_EQ(tx.logicalMin, -generic::kTiltLogicalMax);
  EXPECT_EQ(tx.physicalMin, -generic::kTiltPhysicalMax);
  EXPECT_EQ(tx.unit, 0x14u);
  EXPECT_EQ(tx.unitExponent, 0) << "Pop restored the exponent, then it was set to 0";
  EXPECT_EQ(fieldAt(*r, generic::kTiltYBit).usage, 0x3Eu);
}

TEST(HidDescriptor, WacomVendorLayout) {
  const HidDescriptor d = parseHidDescriptor(kWacomPen);
  ASSERT_EQ(d.inputs.size(), 2u);
  const HidReport* r = d.findInput(wacom::kReportId);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->byteLength(), wacom::kDataBytes + 1);
  const HidField& x = fieldAt(*r, wacom::kXBit);
  EXPECT_EQ(x.usagePage, 0xFF0Du);
  EXPECT_EQ(x.usage, 0x130u);
  EXPECT_EQ(x.bitSize, wacom::kXYSize);
  EXPECT_EQ(x.logicalMax, static_cast<int32_t>(wacom::kXMax));
  EXPECT_EQ(x.application, 0xFF0D0001u);
  EXPECT_EQ(fieldAt(*r, wacom::kYBit).logicalMax, static_cast<int32_t>(wacom::kYMax));
  EXPECT_EQ(fieldAt(*r, wacom::kTiltXBit).logicalMin, -wacom::kTiltLogicalMax);
  ASSERT_NE(d.findInput(wacom::kPadReportId), nullptr);
  EXPECT_EQ(d.findInput(wacom::kPadReportId)->byteLength(), 2u);
  ASSERT_EQ(d.features.count(wacom::kModeReportId), 1u);
  EXPECT_EQ(d.features.at(wacom::kModeReportId).byteLength(), 2u);
}

TEST(HidDescriptor, NoReportIds) {
  const HidDescriptor d = parseHidDescriptor(kNoIdPen);
  EXPECT_FALSE(d.usesReportIds);
  const HidReport* r = d.findInput(0);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->byteLength(), noid::kDataBytes);
  EXPECT_EQ(fieldAt(*r, noid::kYBit).usage, 0x31u);
  EXPECT_EQ(fieldAt(*r, noid::kPressureBit).usagePage, 0x0Du);
}

TEST(HidDescriptor, UsageRangeAndArrays) {
  // Buttons 1..3 as variables, then an array of two 8-bit key slots over usages 4..6.
  std::vector<uint8_t> d = {0x05, 0x09, 0x19, 0x01, 0x29, 0x03, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x03,
                            0x81, 0x02, 0x95, 0x05, 0x81, 0x01, 0x19, 0x04, 0x29, 0x06, 0x25, 0x02, 0x75, 0x08,
                            0x95, 0x02, 0x81, 0x00};
  const HidDescriptor parsed = parseHidDescriptor(d);
  const HidReport& r = parsed.inputs.at(0);
  ASSERT_EQ(r.fields.size(), 3u + 5u + 1u);
  EXPECT_EQ(r.fields[2].usage, 3u);
  EXPECT_EQ(r.fields[2].bitOffset, 2u);
  const HidField& array = r.fields.back();
  EXPECT_TRUE(array.isArray);
  EXPECT_EQ(array.count, 2u);
  EXPECT_EQ(array.bitOffset, 8u);
  EXPECT_EQ(array.usages, (std::vector<uint32_t>{0x00090004, 0x00090005, 0x00090006}));
  EXPECT_EQ(r.byteLength(), 3u);
}

TEST(HidDescriptor, ExtractBitsAcrossBytes) {
  // Write a pattern of fields of every interesting size back to back and read each one back.
  const std::vector<std::pair<uint32_t, int64_t>> fields = {
      {1, 1}, {7, 0x55}, {12, 0xABC}, {16, 0xBEEF}, {24, 0x123456}, {3, 5}, {32, 0xCAFEF00D}, {1, 0}};
  std::vector<uint8_t> data(16, 0);
  uint32_t at = 0;
  std::vector<uint32_t> offsets;
  for (const auto& [size, value] : fields) {
    offsets.push_back(at);
    for (uint32_t i = 0; i < size; ++i)
      if ((static_cast<uint64_t>(value) >> i) & 1u) data[(at + i) / 8] = static_cast<uint8_t>(data[(at + i) / 8] | (1u << ((at + i) % 8)));
    at += size;
  }
  for (std::size_t i = 0; i < fields.size(); ++i)
    EXPECT_EQ(extractBits(data, offsets[i], fields[i].first), static_cast<uint32_t>(fields[i].second))
        << "field " << i << " of " << fields[i].first << " bits at bit " << offsets[i];
}

TEST(HidDescriptor, SignExtension) {
  EXPECT_EQ(signExtend(0x7F, 7), -1);
  EXPECT_EQ(signExtend(0x40, 7), -64);
  EXPECT_EQ(signExtend(0x3F, 7), 63);
  EXPECT_EQ(signExtend(0x800, 12), -2048);
  EXPECT_EQ(signExtend(0xFFFFFFFFu, 32), -1);
  EXPECT_EQ(signExtend(1, 1), -1);
  EXPECT_EQ(signExtend(0xFF80, 8), -128) << "bits above the field are ignored";
  HidField f;
  f.bitOffset = 3;
  f.bitSize = 7;
  f.logicalMin = -63;
  f.isSigned = true;
  const std::vector<uint8_t> data = packReport(0, 2, {{3, 7, -20}});
  EXPECT_EQ(f.read(data), -20);
}

TEST(HidDescriptor, OneByteMinimumIsSignedMaximumFollowsIt) {
  // X: Logical Minimum 0x81 (-127), Maximum 0x7F; Y: 0..0xFF with the maximum written in one byte.
  std::vector<uint8_t> d = {0x05, 0x01, 0x09, 0x30, 0x15, 0x81, 0x25, 0x7F, 0x75, 0x08, 0x95, 0x01, 0x81, 0x02,
                            0x09, 0x31, 0x15, 0x00, 0x25, 0xFF, 0x81, 0x02};
  const HidDescriptor parsed = parseHidDescriptor(d);
  const HidReport& r = parsed.inputs.at(0);
  EXPECT_EQ(r.fields[0].logicalMin, -127);
  EXPECT_EQ(r.fields[0].logicalMax, 127);
  EXPECT_EQ(r.fields[1].logicalMin, 0);
  EXPECT_EQ(r.fields[1].logicalMax, 255);
}

TEST(HidDescriptor, LongItemsAreSkipped) {
  std::vector<uint8_t> d = kNoIdPen;
  d.insert(d.begin(), {0xFE, 0x02, 0x10, 0xAA, 0xBB}); // long item, 2 data bytes
  const HidDescriptor parsed = parseHidDescriptor(d);
  EXPECT_EQ(parsed.longItemsSkipped, 1u);
  EXPECT_EQ(parsed.inputs.at(0).byteLength(), noid::kDataBytes);
}

TEST(HidDescriptor, TruncatedItemNamesOffset) {
  std::vector<uint8_t> d = openPen();
  const std::size_t at = d.size();
  append(d, {0x26, 0xFF}); // Logical Maximum with 2 data bytes, only one present
  std::string message;
  EXPECT_EQ(errorOffset(d, &message), at);
  EXPECT_NE(message.find("byte " + std::to_string(at)), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(HidDescriptor, TruncatedLongItemNamesOffset) {
  std::vector<uint8_t> d = openPen();
  const std::size_t at = d.size();
  append(d, {0xFE, 0x05, 0x10, 0x00});
  EXPECT_EQ(errorOffset(d), at);
}

TEST(HidDescriptor, PopWithoutPush) {
  std::vector<uint8_t> d = openPen();
  append(d, {0xA4, 0xB4}); // balanced
  const std::size_t at = d.size();
  append(d, {0xB4, 0xC0});
  std::string message;
  EXPECT_EQ(errorOffset(d, &message), at);
  EXPECT_NE(message.find("Pop"), std::string::npos) << message;
}

TEST(HidDescriptor, ReportSizeOutOfRange) {
  for (const uint8_t size : {uint8_t{0}, uint8_t{33}}) {
    std::vector<uint8_t> d = openPen();
    const std::size_t at = d.size();
    append(d, {0x75, size, 0x95, 0x01, 0x81, 0x02, 0xC0});
    std::string message;
    EXPECT_EQ(errorOffset(d, &message), at) << "Report Size " << int(size);
    EXPECT_NE(message.find("Report Size " + std::to_string(size)), std::string::npos) << message;
  }
}

TEST(HidDescriptor, InputBeforeReportSize) {
  std::vector<uint8_t> d = openPen();
  append(d, {0x95, 0x01});
  const std::size_t at = d.size();
  append(d, {0x81, 0x02, 0xC0});
  EXPECT_EQ(errorOffset(d), at);
}

TEST(HidDescriptor, ReportIdZero) {
  std::vector<uint8_t> d = openPen();
  const std::size_t at = d.size();
  append(d, {0x85, 0x00, 0xC0});
  EXPECT_EQ(errorOffset(d), at);
}

TEST(HidDescriptor, CollectionsMustBalance) {
  std::vector<uint8_t> extra = openPen();
  append(extra, {0xC0});
  const std::size_t at = extra.size();
  append(extra, {0xC0});
  EXPECT_EQ(errorOffset(extra), at);

  const std::vector<uint8_t> unclosed = openPen();
  EXPECT_EQ(errorOffset(unclosed), 4u) << "names the Collection item left open";
}

TEST(HidDescriptor, UsageRangeErrors) {
  std::vector<uint8_t> backwards = openPen();
  append(backwards, {0x19, 0x05});
  const std::size_t at = backwards.size();
  append(backwards, {0x29, 0x02, 0xC0});
  EXPECT_EQ(errorOffset(backwards), at);

  std::vector<uint8_t> noMax = openPen();
  const std::size_t minAt = noMax.size();
  append(noMax, {0x19, 0x01, 0x75, 0x01, 0x95, 0x01, 0x81, 0x02, 0xC0});
  EXPECT_EQ(errorOffset(noMax), minAt);
}

TEST(HidDescriptor, ReservedItemType) {
  std::vector<uint8_t> d = openPen();
  const std::size_t at = d.size();
  append(d, {0x0D, 0x00, 0xC0}); // type 3 with tag 0: reserved
  EXPECT_EQ(errorOffset(d), at);
}

TEST(HidDescriptor, FieldsBeforeFirstReportId) {
  std::vector<uint8_t> d = openPen();
  const std::size_t at = d.size() + 4;
  append(d, {0x75, 0x08, 0x95, 0x01, 0x81, 0x03, 0x85, 0x01, 0x81, 0x03, 0xC0});
  EXPECT_EQ(errorOffset(d), at);
}

TEST(HidDescriptor, WhatItKeepsIsBounded) {
  // Usage ranges of 65,536 usages each, five bytes apiece: the second before one main item is too many.
  std::vector<uint8_t> ranges = openPen();
  append(ranges, {0x19, 0x00, 0x2A, 0xFF, 0xFF});
  const std::size_t secondAt = ranges.size() + 2;
  append(ranges, {0x19, 0x00, 0x2A, 0xFF, 0xFF, 0x75, 0x08, 0x95, 0x01, 0x81, 0x00, 0xC0});
  std::string message;
  EXPECT_EQ(errorOffset(ranges, &message), secondAt);
  EXPECT_NE(message.find("more than 65536 usages before one main item"), std::string::npos) << message;

  // Input items of 4,096 one-bit variables each, one report apiece: the 17th passes 65,536 fields
  // in all.
  std::vector<uint8_t> fields = openPen();
  append(fields, {0x75, 0x01, 0x96, 0x00, 0x10}); // Report Size (1), Report Count (4096)
  std::size_t seventeenthAt = 0;
  for (uint8_t id = 1; id <= 17; ++id) {
    append(fields, {0x85, id});
    if (id == 17) seventeenthAt = fields.size();
    append(fields, {0x81, 0x02}); // Input (Data, Variable, Absolute)
  }
  append(fields, {0xC0});
  EXPECT_EQ(errorOffset(fields, &message), seventeenthAt);
  EXPECT_NE(message.find("more than 65536 fields in all reports together"), std::string::npos) << message;
  fields.erase(fields.end() - 5, fields.end() - 1); // without the 17th: 16 full reports parse
  EXPECT_EQ(errorOffset(fields), std::string::npos);
}

