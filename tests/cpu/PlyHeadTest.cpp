// PLY heads: ASCII and binary little-endian bodies give the same head, and each kind of bad input
// (wrong magic, unknown property type, truncated body, counts the file cannot hold, NaN
// coordinates, indices out of range, big-endian bodies) fails naming the file and the header line,
// body line or byte offset. The published head from ../shared/data loads when it is there.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "Head.h"
#include "HeadFile.h"
#include "ScalpPatch.h"

using namespace hs::compute;

namespace {

// Cube [-1,1]^3: 8 corners, 6 quads wound counter-clockwise seen from outside.
const float kCorners[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};

class PlyHeadFiles : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    mDir = std::filesystem::temp_directory_path() /
           (std::string("hs_plyhead_") + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(mDir);
  }
  void TearDown() override { std::filesystem::remove_all(mDir); }

  std::filesystem::path write(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path path = mDir / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  static std::string asciiCube(const std::string& extraVertexText = "") {
    std::string s = "ply\nformat ascii 1.0\ncomment a cube\nelement vertex 8\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& c : kCorners)
      s += std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]) + extraVertexText + "\n";
    for (const auto& q : kQuads)
      s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
           std::to_string(q[3]) + "\n";
    return s;
  }

  // Binary: x, y, z as float, an extra double per vertex (skipped), an extra element (skipped).
  static std::string binaryCube(std::uint32_t faceCount = 6) {
    std::string s = "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                    "property float z\nproperty double s\nelement face " +
                    std::to_string(faceCount) +
                    "\nproperty list uchar int vertex_indices\nelement edge 1\nproperty int a\nend_header\n";
    for (const auto& c : kCorners) {
      for (const float v : c) s.append(reinterpret_cast<const char*>(&v), 4);
      const double extra = 0.5;
      s.append(reinterpret_cast<const char*>(&extra), 8);
    }
    for (std::uint32_t f = 0; f < std::min(faceCount, 6u); ++f) {
      s.push_back(4);
      for (const int i : kQuads[f]) s.append(reinterpret_cast<const char*>(&i), 4);
    }
    const int edge = 3;
    s.append(reinterpret_cast<const char*>(&edge), 4);
    return s;
  }

  // Loading must fail with a message that starts with `where` (after the path) and contains `what`.
  void expectError(const std::string& bytes, const std::string& where, const std::string& what) const {
    const std::filesystem::path path = write("bad.ply", bytes);
    try {
      loadPlyHead(path);
      ADD_FAILURE() << "no error for a file expected to fail with " << what;
    } catch (const HeadError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path.string() + where, 0), 0u) << message << "\nexpected to start with " << where;
      EXPECT_NE(message.find(what), std::string::npos) << message << "\nexpected to contain " << what;
    }
  }

  std::filesystem::path mDir;
};

TEST_F(PlyHeadFiles, AsciiAndBinaryCubesGiveTheSameHead) {
  const auto ascii = loadPlyHead(write("ascii.ply", asciiCube()));
  const auto binary = loadPlyHead(write("binary.ply", binaryCube()));
  for (const Head* head : {ascii.get(), binary.get()}) {
    EXPECT_EQ(head->mesh().positions.size(), 8u);
    EXPECT_EQ(head->mesh().triangleCount(), 12u);
    EXPECT_NEAR(head->signedDistance(glm::vec3(0.0f)), -1.0f, 0.05f);
    EXPECT_NEAR(head->signedDistance(glm::vec3(0.0f, 2.0f, 0.0f)), 1.0f, 0.05f);
  }
  EXPECT_EQ(ascii->mesh().positions, binary->mesh().positions);
}

TEST_F(PlyHeadFiles, ScaleAndUpAxisTurnTheMesh) {
  // A box taller along z than along y: with up = z its height lands on y.
  std::string text = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& c : kCorners) text += std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(3 * c[2]) + "\n";
  for (const auto& q : kQuads) text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + "\n";
  const auto head = loadPlyHead(write("tall.ply", text), 0.01f, glm::vec3(0, 0, 1));
  const Bounds b = head->mesh().bounds();
  EXPECT_NEAR(b.extent().y, 0.06f, 1e-6f);
  EXPECT_NEAR(b.extent().x, 0.02f, 1e-6f);
  EXPECT_NEAR(b.extent().z, 0.02f, 1e-6f);
}

TEST_F(PlyHeadFiles, BadInputNamesTheLineOrByte) {
  expectError("plx\nformat ascii 1.0\n", ":1:", "expected the magic line 'ply'");
  expectError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float16 x\n", ":4:", "expected a property type");
  expectError("ply\nformat binary_big_endian 1.0\n", ":2:", "ascii or binary_little_endian");
  expectError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n", ":6:",
              "expected 'end_header'");
  expectError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nelement face 0\n"
              "property list uchar int vertex_indices\nend_header\n", ":8:",
              "expected a scalar property 'z'");

  // A NaN coordinate in the ASCII body: header lines 1-10, the third vertex is line 13.
  std::string nan = asciiCube();
  nan.replace(nan.find("1.000000 1.000000 -1.000000"), 27, "1.0 nan -1.0");
  expectError(nan, ":13:", "expected a finite y coordinate of vertex 2");

  // A face naming vertex 9 of 8.
  std::string index = asciiCube();
  index.replace(index.rfind("4 0 4 7 3"), 9, "4 0 4 9 3");
  expectError(index, ":24:", "expected a vertex index in [0, 7] in face 5, got 9");

  // Counts the file cannot hold fail before anything is read.
  const std::string billions = binaryCube(3000000000u);
  expectError(billions, ": byte ", "the header's element counts need at least");

  // Truncated binary body: the byte offset where data ran out.
  const std::string full = binaryCube();
  const std::string truncated = full.substr(0, full.size() - 10);
  const std::size_t header = full.find("end_header\n") + 11;
  const std::size_t lastFace = header + 8 * 20 + 5 * 17;
  expectError(truncated, ": byte " + std::to_string(lastFace + 1 + 8), "expected property 'vertex_indices' of face 5");

  // A binary NaN coordinate names its byte.
  std::string binaryNan = full;
  const float nanValue = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(binaryNan.data() + header + 20 + 4, &nanValue, 4);
  expectError(binaryNan, ": byte " + std::to_string(header + 24), "expected a finite y coordinate of vertex 1");
}

TEST_F(PlyHeadFiles, EveryCountIsBoundedByTheFileBeforeAnythingIsAllocated) {
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 6\nproperty list uchar int vertex_indices\n";
  std::string body = asciiCube().substr(asciiCube().find("end_header\n") + 11);
  // An element of no properties takes no bytes, so no size could bound it: any count but 0 is
  // refused at its line (it used to be skipped record by record, for minutes).
  const std::string empty = header + "element junk 100000000000\nend_header\n" + body;
  expectError(empty, ":9:", "element 'junk' has 100000000000 records but no properties (0 bytes each)");
  expectError(binaryCube().replace(binaryCube().find("element edge 1\nproperty int a\n"), 30, "element edge 5\n"), ":10:",
              "element 'edge' has 5 records but no properties");
  EXPECT_NO_THROW(loadPlyHead(write("zero.ply", header + "element junk 0\nend_header\n" + body)));

  // ASCII: every value takes 2 bytes at least, so 4e9 vertices need 24e9 bytes; refused before the
  // vertices are allocated (std::bad_alloc before).
  const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n";
  expectError(ascii, ": byte 163: ", "the header's element counts need at least 24000000000 bytes of data (element "
                                     "'vertex' (line 3) has 4000000000 records of at least 6 bytes (2 a value)), the "
                                     "file has 6");
  // A compact file loads: one-digit values, the last without a newline.
  const std::string tight = "ply\nformat ascii 1.0\nelement vertex 3\nproperty uchar x\nproperty uchar y\n"
                            "property uchar z\nelement face 1\nproperty list uchar uchar vertex_indices\nend_header\n"
                            "0 0 0\n1 0 0\n0 1 0\n3 0 1 2";
  EXPECT_EQ(loadPlyHead(write("tight.ply", tight))->mesh().triangleCount(), 1u);
  std::string five = tight;
  five.replace(five.find("vertex 3"), 8, "vertex 5");
  expectError(five, ": byte ", "need at least 30 bytes of data (element 'vertex' (line 3) has 5 records");

  // A record size times a count past 2^64 does not wrap around to a small number.
  const std::string wrap = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                           "element big 6148914691236517206\nproperty uchar a\nproperty uchar b\nproperty uchar c\n"
                           "end_header\n" + std::string(49, '\0');
  expectError(wrap, ": byte ", "need at least 2^64 bytes of data (element 'big' (line 9)");
}

TEST_F(PlyHeadFiles, AnElementNameIsDeclaredOnce) {
  // Found by fuzzing: a second, shorter vertex element replaced the vertices the faces had been
  // checked against, and the head read past its vertices (SIGSEGV in `hairsketch info`).
  std::string twice = binaryCube();
  const std::string second = "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  twice.insert(twice.find("end_header\n"), second);
  twice += std::string(36, '\0');
  expectError(twice, ":12:", "element 'vertex' declared a second time (first on line 3): expected one element of each name");
  std::string faces = asciiCube();
  faces.insert(faces.find("end_header\n"), "element face 0\n");
  expectError(faces, ":10:", "element 'face' declared a second time (first on line 8)");
}

TEST(PlyHead, BangsHeadLoadsAndTakesAScalpPatch) {
  const std::filesystem::path path = std::filesystem::path(HS_SHARED_DATA_DIR) / "Bangs_head.ply";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (third-party data in ../shared/data)";
  // Millimetres, +x up (the frame its groom Bangs_100.hair is in).
  const auto head = loadPlyHead(path, 0.001f, glm::vec3(1, 0, 0));
  EXPECT_EQ(head->mesh().positions.size(), 3943u);
  EXPECT_EQ(head->mesh().triangleCount(), 7694u);
  const Bounds b = head->mesh().bounds();
  EXPECT_NEAR(b.extent().y, 0.2873f, 1e-3f); // the height of the bust
  // Inside near the middle, outside well above the crown.
  EXPECT_LT(head->signedDistance(b.center()), -0.03f);
  EXPECT_GT(head->signedDistance(b.center() + glm::vec3(0, 0.3f, 0)), 0.1f);
  const ScalpPatch patch = ScalpPatch::fit(*head);
  const glm::vec3 crown = patch.position({0.5f, 0.5f});
  EXPECT_GT(crown.y, b.max.y - 0.05f);
  EXPECT_NEAR(head->signedDistance(crown), 0.002f, 0.004f);
}

} // namespace
