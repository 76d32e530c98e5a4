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

TEST(CyHairFile, ReadsTheSharedBangsGroom) {
  const std::filesystem::path path = std::filesystem::path(HS_SHARED_DATA_DIR) / "Bangs_100.hair";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const StrandSet s = readCyHair(path);
  EXPECT_EQ(s.pointCounts.size(), 100u);
  EXPECT_EQ(s.points.size(), 1165u);
}

} // namespace
} // namespace hs::compute
