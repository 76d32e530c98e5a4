// USD text export: the layer names the curves, points, widths and time samples it was given (the
// Pixar library's own reading of it is checked by tests/cli/usd_check.py), floats survive the text
// exactly, and bad frames fail with the path and nothing written.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "UsdExport.h"

using namespace hs::compute;

namespace {

class UsdFiles : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    mDir = std::filesystem::temp_directory_path() /
           (std::string("hs_usd_") + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(mDir);
  }
  void TearDown() override { std::filesystem::remove_all(mDir); }
  static std::string read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static StrandSet twoStrands(float shift) {
    StrandSet s;
    s.pointCounts = {2, 3};
    s.points = {{0.1f + shift, 0, 0}, {0.2f, 0, 0}, {0, 1.0f / 3.0f, 0}, {0, 0.5f, 0}, {0, 0.75f, 1e-7f}};
    s.thickness = {0.001f, 0.0005f, 0.001f, 0.0007f, 0.0004f};
    return s;
  }
  std::filesystem::path mDir;
};

TEST_F(UsdFiles, OneFrameHasNoTimeSamples) {
  const auto path = mDir / "rest.usda";
  const StrandSet s = twoStrands(0.0f);
  writeUsda(std::span<const StrandSet>(&s, 1), path, {24.0, 1.0, "test"});
  const std::string text = read(path);
  EXPECT_EQ(text.rfind("#usda 1.0\n", 0), 0u);
  EXPECT_NE(text.find("def BasisCurves \"Strands\""), std::string::npos);
  EXPECT_NE(text.find("int[] curveVertexCounts = [2, 3]"), std::string::npos);
  EXPECT_NE(text.find("point3f[] points = [(0.1, 0, 0), (0.2, 0, 0), (0, 0.33333334, 0), (0, 0.5, 0), (0, 0.75, 1e-07)]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("float[] widths = [0.001, 5e-04, 0.001, 7e-04, 4e-04] (\n            interpolation = \"vertex\""),
            std::string::npos);
  EXPECT_EQ(text.find("timeSamples"), std::string::npos);
  EXPECT_NE(text.find("upAxis = \"Y\""), std::string::npos);
}

TEST_F(UsdFiles, FramesBecomeTimeSamples) {
  const auto path = mDir / "anim.usda";
  const std::vector<StrandSet> frames = {twoStrands(0.0f), twoStrands(0.5f), twoStrands(1.0f)};
  writeUsda(frames, path, {30.0, 1.0, "test"});
  const std::string text = read(path);
  EXPECT_NE(text.find("endTimeCode = 2"), std::string::npos);
  EXPECT_NE(text.find("timeCodesPerSecond = 30"), std::string::npos);
  EXPECT_NE(text.find("point3f[] points.timeSamples = {\n            0: [(0.1, 0, 0)"), std::string::npos);
  EXPECT_NE(text.find("            1: [(0.6, 0, 0)"), std::string::npos);
  EXPECT_NE(text.find("            2: [(1.1, 0, 0)"), std::string::npos);
  EXPECT_NE(text.find("float3[] extent.timeSamples"), std::string::npos);
}

TEST_F(UsdFiles, BadFramesNameThePathAndWriteNothing) {
  const auto path = mDir / "bad.usda";
  std::vector<StrandSet> frames = {twoStrands(0.0f), twoStrands(0.0f)};
  frames[1].pointCounts = {3, 2};
  try {
    writeUsda(frames, path, {});
    ADD_FAILURE() << "no error for frames with different strands";
  } catch (const UsdExportError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": frame 1: the strands differ"), std::string::npos) << e.what();
  }
  frames[1] = twoStrands(0.0f);
  frames[1].points[3].y = std::numeric_limits<float>::infinity();
  EXPECT_THROW(writeUsda(frames, path, {}), UsdExportError);
  EXPECT_THROW(writeUsda(std::span<const StrandSet>(), path, {}), UsdExportError);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(mDir), std::filesystem::directory_iterator()), 0);
}

} // namespace
