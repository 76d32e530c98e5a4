// OBJ heads: the parser's forms and its errors (each naming file and line), the signed distance
// grid on shapes with known distances, and the real bust from ../shared/data when it is there.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "Head.h"
#include "HeadFile.h"
#include "MeshDistanceGrid.h"

using namespace hs::compute;

namespace {

class ObjHeadFiles : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    mDir = std::filesystem::temp_directory_path() /
           (std::string("hs_objhead_") + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(mDir);
  }
  void TearDown() override { std::filesystem::remove_all(mDir); }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = mDir / name;
    std::ofstream(path) << text;
    return path;
  }

  // Expects loading `text` to fail with a message that starts "NAME.obj:LINE:" and contains `what`.
  void expectError(const std::string& text, int line, const std::string& what) const {
    const std::filesystem::path path = write("bad.obj", text);
    try {
      loadObjHead(path);
      ADD_FAILURE() << "no error for:\n" << text;
    } catch (const HeadError& e) {
      const std::string message = e.what();
      const std::string where = path.string() + ":" + std::to_string(line) + ":";
      EXPECT_EQ(message.rfind(where, 0), 0u) << message << "\nexpected to start with " << where;
      EXPECT_NE(message.find(what), std::string::npos) << message << "\nexpected to contain " << what;
    }
  }

  std::filesystem::path mDir;
};

// Cube [-1,1]^3 as quads, wound counter-clockwise seen from outside; the corner forms vary.
const char* kCube = R"(# a cube
mtllib cube.mtl
o Cube
v -1 -1 -1
v  1 -1 -1
v -1  1 -1
v  1  1 -1
v -1 -1  1
v  1 -1  1
v -1  1  1
v  1  1  1
vt 0 0
vt 1 0
vn 0 0 -1
vn 0 0 1
g sides
usemtl skin
s 1
f 1/1 3/2 4/1 2/2
f 5//2 6//2 8//2 7//2
f 1/1/1 2/2/1 6/1/1 5/2/1
f 3 7 8 4
f 1 5 7 3
f -7 -5 -1 -3
)";

} // namespace

TEST_F(ObjHeadFiles, CubeSignedDistance) {
  const auto head = loadObjHead(write("cube.obj", kCube));
  EXPECT_EQ(head->mesh().triangleCount(), 12u);
  EXPECT_EQ(head->mesh().positions.size(), head->mesh().normals.size());
  EXPECT_EQ(head->description(), "cube.obj (8 vertices)");
  EXPECT_NEAR(head->signedDistance({0, 0, 0}), -1.0f, 0.02f) << "inside is negative";
  // Near a face the trilinear sample of exact distances is exact up to rounding.
  for (const float d : {-0.2f, -0.05f, 0.05f, 0.2f}) {
    EXPECT_NEAR(head->signedDistance({0.1f, 0.2f, 1.0f + d}), d, 1e-3f) << d;
    EXPECT_NEAR(head->signedDistance({1.0f + d, -0.3f, 0.1f}), d, 1e-3f) << d;
    EXPECT_NEAR(head->signedDistance({0.2f, -1.0f - d, -0.4f}), d, 1e-3f) << d;
  }
  EXPECT_GT(head->signedDistance({1.1f, 1.1f, 1.1f}), 0.15f) << "outside a corner";
  // Outside the grid: distance to the grid box plus the boundary value, still growing.
  EXPECT_NEAR(head->signedDistance({0.0f, 0.0f, 10.0f}), 9.0f, 0.02f);
  EXPECT_GT(head->gradient({0.0f, 0.0f, 1.05f}).z, 0.99f);
}

TEST_F(ObjHeadFiles, InsideOutCubeIsFlipped) {
  const std::string text = "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
                           "f 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";
  const auto head = loadObjHead(write("inside_out.obj", text));
  EXPECT_LT(head->signedDistance({0, 0, 0}), -0.9f);
  EXPECT_NEAR(head->signedDistance({0, 0, 1.1f}), 0.1f, 1e-3f);
}

TEST_F(ObjHeadFiles, TetrahedronWithScaleAndNegativeIndices) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                           "f -4 -2 -3\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const auto head = loadObjHead(write("tet.obj", text), 2.0f);
  const Bounds b = head->mesh().bounds();
  EXPECT_EQ(b.max, glm::vec3(2.0f));
  EXPECT_LT(head->signedDistance({0.3f, 0.3f, 0.3f}), 0.0f);
  EXPECT_NEAR(head->signedDistance({0.5f, 0.5f, -0.1f}), 0.1f, 1e-3f);
  EXPECT_NEAR(head->signedDistance({0.5f, 0.5f, 0.1f}), -0.1f, 1e-3f);
  EXPECT_GT(head->signedDistance({2.0f, 2.0f, 2.0f}), 1.0f);
}

TEST(MeshDistanceGrid, SampleMatchesExactDistanceNearTheSurface) {
  // An octahedron: slanted faces, edges and vertices all take part in the sign.
  const std::vector<glm::vec3> p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const std::vector<std::uint32_t> t = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  const MeshDistanceGrid grid(p, t, 64);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.3f, 1.3f);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 q(u(rng), u(rng), u(rng));
    const float exact = grid.exactDistance(q);
    // Analytic distance to the octahedron is |x|+|y|+|z|-1 over sqrt(3) on the faces' side.
    if (std::abs(exact) < 0.1f) {
      EXPECT_EQ(exact < 0.0f, std::abs(q.x) + std::abs(q.y) + std::abs(q.z) < 1.0f) << "sign at " << i;
      // Trilinear interpolation errs by at most the field's curvature over one cell.
      EXPECT_NEAR(grid.sample(q), exact, grid.cellSize()) << "point " << i;
    }
  }
}

TEST_F(ObjHeadFiles, MalformedFilesNameFileAndLine) {
  expectError("v 0 0 0\nv 1 x 0\n", 2, "expected a number for the y coordinate, got 'x'");
  expectError("v 0 0\n", 1, "expected 3 coordinates after 'v', got 2");
  expectError("v 0 0 0\nv nan 0 0\n", 2, "expected a finite x coordinate, got 'nan'");
  expectError("v 0 0 inf\n", 1, "expected a finite z coordinate, got 'inf'");
  expectError("v 0 0 1e999\n", 1, "expected a finite z coordinate");
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, "vertex index 4 out of range");
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", 4, "vertex index -4 out of range");
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\n\n# two\nf 1 2\n", 6, "expected at least 3 vertices in a face, got 2");
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", 4, "expected a nonzero integer vertex index");
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3//1\n", 4, "normal index 1 out of range");
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/\n", 4, "expected v, v/vt, v//vn or v/vt/vn, got '3/'");
  expectError("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 q\n", 4, "expected a number for the z coordinate");
}

TEST_F(ObjHeadFiles, NoFacesAndMissingFile) {
  const std::filesystem::path empty = write("empty.obj", "# nothing\nv 0 0 0\nv 1 0 0\n");
  try {
    loadObjHead(empty);
    ADD_FAILURE() << "no error";
  } catch (const HeadError& e) {
    EXPECT_EQ(std::string(e.what()), empty.string() + ": no faces");
  }
  const std::filesystem::path missing = mDir / "missing.obj";
  try {
    loadObjHead(missing);
    ADD_FAILURE() << "no error";
  } catch (const HeadError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

TEST(MeshHead, CornersPastTheVerticesAreRefused) {
  const std::vector<glm::vec3> triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  try {
    makeMeshHead("mesh.ply", triangle, {0, 1, 2, 2, 1, 3}, 1.0f);
    FAIL() << "a corner naming vertex 3 of 3 was accepted";
  } catch (const HeadError& e) {
    EXPECT_STREQ(e.what(), "mesh.ply: triangle 1 names vertex 3 of 3");
  }
  EXPECT_THROW(makeMeshHead("mesh.ply", triangle, {0, 1}, 1.0f), HeadError);
}

TEST(ObjHead, Demosthenes) {
  const std::filesystem::path path = std::filesystem::path(HS_SHARED_DATA_DIR) / "demosthenes-low-res.obj";
  if (!std::filesystem::exists(path)) {
    GTEST_SKIP() << path << " is absent (third-party data in ../shared/data)";
  }
  const auto start = std::chrono::steady_clock::now();
  const auto head = loadObjHead(path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("demosthenes: load + distance grid %.3f s\n", seconds);
  // Well under a second on one core of a laptop; generous here for loaded CI machines.
  EXPECT_LT(seconds, 3.0);
  EXPECT_EQ(head->mesh().triangleCount(), 16719u);
  EXPECT_EQ(head->description(), "demosthenes-low-res.obj (8394 vertices)");
  const SkullFrame& s = head->skull();
  EXPECT_LT(head->signedDistance(s.center), -0.3f * s.radius) << "skull centre inside the head";
  EXPECT_GT(s.radius, 0.3f);
  EXPECT_LT(s.radius, 0.8f);
  EXPECT_GT(s.center.y, 1.3f) << "the skull is at the top of the bust";
  // Vertices lie on the zero set (up to interpolation over a cell, about 0.04 units here), and
  // points a few cells along the normal are on the right side.
  const Mesh& m = head->mesh();
  int wrongSide = 0;
  int checked = 0;
  for (std::size_t i = 0; i < m.positions.size(); i += 13) {
    EXPECT_NEAR(head->signedDistance(m.positions[i]), 0.0f, 0.03f) << "vertex " << i;
    wrongSide += head->signedDistance(m.positions[i] + 0.1f * m.normals[i]) <= 0.0f;
    wrongSide += head->signedDistance(m.positions[i] - 0.1f * m.normals[i]) >= 0.0f;
    checked += 2;
  }
  // Thin parts (the folds of the drapery) are thinner than 0.1: a few points land inside them.
  EXPECT_LT(wrongSide, checked / 20) << wrongSide << " of " << checked;
}
