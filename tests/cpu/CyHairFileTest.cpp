#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "CyHairFile.h"

namespace hs::compute {
namespace {

std::filesystem::path tempDir() {
  auto dir = std::filesystem::temp_directory_path() / ("hs-cyhair-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  return dir;
}

StrandSet twoStrands() {
  StrandSet s;
  s.pointCounts = {3, 2};
  s.points = {{0, 0, 0}, {0, -1, 0}, {0.5f, -2, 0}, {1, 0, 0}, {1, -1, 0.25f}};
  s.thickness = {0.1f, 0.08f, 0.05f, 0.1f, 0.02f};
  return s;
}

TEST(CyHairFile, RoundTripKeepsEveryPoint) {
  const auto path = tempDir() / "round.hair";
  writeCyHair(twoStrands(), path, "test");
  EXPECT_EQ(std::filesystem::file_size(path), 128u + 2 * 2 + 5 * 12 + 5 * 4);
  const StrandSet back = readCyHair(path);
  EXPECT_EQ(back.pointCounts, twoStrands().pointCounts);
  EXPECT_EQ(back.points, twoStrands().points);
  EXPECT_EQ(back.thickness, twoStrands().thickness);
}

TEST(CyHairFile, RefusesBadStrandsAndKeepsTheOldFile) {
  const auto path = tempDir() / "keep.hair";
  writeCyHair(twoStrands(), path, "good");
  StrandSet bad = twoStrands();
  bad.points[1].y = std::nanf("");
  EXPECT_THROW(writeCyHair(bad, path, "bad"), HairFileError);
  bad = twoStrands();
  bad.pointCounts = {1, 4};
  EXPECT_THROW(writeCyHair(bad, path, "bad"), HairFileError);
  EXPECT_EQ(readCyHair(path).points, twoStrands().points);
}

TEST(CyHairFile, TruncatedAndWrongFilesNameTheProblem) {
  const auto dir = tempDir();
  writeCyHair(twoStrands(), dir / "full.hair", "x");
  std::ifstream in(dir / "full.hair", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  {
    std::ofstream out(dir / "short.hair", std::ios::binary);
    out.write(bytes.data(), 140);
  }
  try {
    readCyHair(dir / "short.hair");
    FAIL();
  } catch (const HairFileError& e) {
    EXPECT_NE(std::string(e.what()).find("bytes"), std::string::npos) << e.what();
  }
  bytes[0] = 'X';
  {
    std::ofstream out(dir / "magic.hair", std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  try {
    readCyHair(dir / "magic.hair");
    FAIL();
  } catch (const HairFileError& e) {
    EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos) << e.what();
  }
}

// A 128-byte header with these counts and flags (default thickness 1, default segments as given),
// followed by `body`.
std::vector<std::byte> header(std::uint32_t hairs, std::uint32_t points, std::uint32_t arrays, std::uint32_t segments,
                              std::size_t bodyBytes = 0) {
  std::vector<std::byte> b(128 + bodyBytes, std::byte{0});
  std::memcpy(b.data(), "HAIR", 4);
  const float one = 1.0f;
  std::memcpy(b.data() + 4, &hairs, 4);
  std::memcpy(b.data() + 8, &points, 4);
  std::memcpy(b.data() + 12, &arrays, 4);
  std::memcpy(b.data() + 16, &segments, 4);
  std::memcpy(b.data() + 20, &one, 4);
  return b;
}

std::string refusal(std::vector<std::byte> bytes) {
  try {
    parseCyHair(std::move(bytes), "x.hair");
  } catch (const HairFileError& e) {
    return e.what();
  }
  return "(read)";
}

TEST(CyHairFile, WithoutASegmentsArrayTheDefaultMustAddUp) {
  // 3 strands of the default 2 segments, points only: 9 points.
  const StrandSet s = parseCyHair(header(3, 9, 2, 2, 9 * 12), "x.hair");
  EXPECT_EQ(s.pointCounts, (std::vector<std::uint32_t>{3, 3, 3}));
  EXPECT_EQ(s.points.size(), 9u);
  EXPECT_EQ(s.thickness, std::vector<float>(9, 1.0f));
  EXPECT_EQ(refusal(header(3, 8, 2, 2, 8 * 12)),
            "x.hair: byte 16: 3 strands of the default 2 segments (the file has no segments array) make 9 points, the "
            "header says 8");
  // Segments + 1 wraps to 0 in 32 bits: 0xFFFFFFF0 strands of no points each used to pass every
  // check and loop over (or allocate) four billion strands.
  EXPECT_EQ(refusal(header(0xFFFFFFF0u, 0, 2, 0xFFFFFFFFu)),
            "x.hair: byte 16: 4294967280 strands of the default 4294967295 segments (the file has no segments array) "
            "make 18446744004990074880 points, the header says 0");
  EXPECT_EQ(refusal(header(0x40000000u, 0x40000000u, 2, 0)).find("x.hair: header promises 1073741824 strands"), 0u);
}

TEST(CyHairFile, ShortHeaderNamesTheFieldOrItsSize) {
  std::vector<std::byte> bytes = header(0, 0, 2, 0);
  bytes.resize(20);
  EXPECT_EQ(refusal(bytes), "x.hair: byte 20: expected default thickness, file ends at byte 20");
  bytes = header(0, 0, 2, 0);
  bytes.resize(40);
  EXPECT_EQ(refusal(bytes), "x.hair: header promises 0 strands and 0 points (128 bytes) but the file has 40 bytes");
}

TEST(CyHairFile, ReadsTheSharedBangsGroom) {
  const std::filesystem::path path = std::filesystem::path(HS_SHARED_DATA_DIR) / "Bangs_100.hair";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const StrandSet s = readCyHair(path);
  EXPECT_EQ(s.pointCounts.size(), 100u);
  EXPECT_EQ(s.points.size(), 1165u);
}

} // namespace
} // namespace hs::compute
