// USC-HairSalon .data strands: a written file reads back exactly, and each kind of bad input
// (truncated, counts the size cannot hold, billions of strands, NaN, trailing bytes) fails naming
// the file and the byte offset; a failed write leaves nothing behind.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "UscHairFile.h"

using namespace hs::compute;

namespace {

class UscHairFiles : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    mDir = std::filesystem::temp_directory_path() /
           (std::string("hs_usc_") + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(mDir);
  }
  void TearDown() override { std::filesystem::remove_all(mDir); }

  std::filesystem::path writeBytes(const std::string& bytes) const {
    const std::filesystem::path path = mDir / "bad.data";
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  static void putInt(std::string& s, std::int32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }
  static void putFloat(std::string& s, float v) { s.append(reinterpret_cast<const char*>(&v), 4); }

  void expectError(const std::string& bytes, const std::string& where, const std::string& what) const {
    const std::filesystem::path path = writeBytes(bytes);
    try {
      readUscHair(path);
      ADD_FAILURE() << "no error, expected " << what;
    } catch (const HairFileError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path.string() + ": " + where, 0), 0u) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message << "\nexpected to contain " << what;
    }
  }

  std::filesystem::path mDir;
};

TEST_F(UscHairFiles, WrittenStrandsReadBackExactly) {
  StrandSet s;
  s.pointCounts = {3, 1, 2};
  s.points = {{0.1f, 0.2f, 0.3f}, {1e-7f, -4.5f, 3.25f}, {7, 8, 9}, {0.5f, 0.5f, 0.5f}, {-1, -2, -3}, {1e30f, 0, 0}};
  const auto path = mDir / "ok.data";
  writeUscHair(s, path);
  EXPECT_EQ(std::filesystem::file_size(path), 4u + 3u * 4u + 6u * 12u);
  const StrandSet r = readUscHair(path);
  EXPECT_EQ(r.pointCounts, s.pointCounts);
  EXPECT_EQ(r.points, s.points);
  EXPECT_TRUE(r.thickness.empty());
}

TEST_F(UscHairFiles, BadInputNamesTheByteOffset) {
  std::string good;
  putInt(good, 2);
  putInt(good, 2);
  for (int i = 0; i < 6; ++i) putFloat(good, static_cast<float>(i));
  putInt(good, 1);
  for (int i = 0; i < 3; ++i) putFloat(good, 1.0f);

  expectError(good.substr(0, 2), "byte 0", "expected the strand count (int32)");
  expectError(good.substr(0, good.size() - 4), "byte 32", "expected a point count for strand 1 in [0, 0]");
  expectError(good + "xy", "byte 48", "expected the end of the file after 2 strands, 2 bytes follow");

  std::string billions;
  putInt(billions, 2000000000);
  putInt(billions, 1);
  expectError(billions, "byte 0", "expected a strand count in [0, 1]");
  std::string negative;
  putInt(negative, -3);
  expectError(negative, "byte 0", "got -3");

  std::string hugePoints = good;
  const std::int32_t huge = 1 << 30;
  std::memcpy(hugePoints.data() + 4, &huge, 4);
  expectError(hugePoints, "byte 4", "expected a point count for strand 0");

  std::string nan = good;
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(nan.data() + 8 + 12 + 4, &inf, 4);
  expectError(nan, "byte 20", "expected finite coordinates for point 1 of strand 0");
}

TEST_F(UscHairFiles, AFailedWriteLeavesNothing) {
  StrandSet s;
  s.pointCounts = {2};
  s.points = {{0, 0, 0}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}};
  const auto path = mDir / "nan.data";
  EXPECT_THROW(writeUscHair(s, path), HairFileError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(mDir), std::filesystem::directory_iterator()), 0);
}

} // namespace
