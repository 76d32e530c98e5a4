// Importing grooms: clustering by root proximity, the skeleton choice, root snapping and the report
// of far roots, resampling of long strands, the up axis; the scene fields that carry explicit
// imitators (read, written, refused when malformed); and, through the CPU reference of the
// formation passes, that an imported groom is rebuilt exactly at rest. The published groom from
// ../shared/data is imported when it is there.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "CyHairFile.h"
#include "ExplicitStrands.h"
#include "GroomImport.h"
#include "HairLayout.h"
#include "Head.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "SceneFile.h"
#include "FormationReference.h"

using namespace hs::compute;

namespace {

// A point on the head's surface in direction `d` from the skull centre.
glm::vec3 onSurface(const Head& head, glm::vec3 d) {
  glm::vec3 p = head.skull().center + head.skull().radius * glm::normalize(d);
  for (int i = 0; i < 8; ++i) p -= head.signedDistance(p) * head.gradient(p);
  return p;
}

// A strand of `n` points from `root`, first out along the surface normal, then down.
void addStrand(StrandSet& set, const Head& head, glm::vec3 root, std::uint32_t n, float step = 0.01f) {
  set.pointCounts.push_back(n);
  const glm::vec3 normal = head.gradient(root);
  glm::vec3 p = root;
  for (std::uint32_t j = 0; j < n; ++j) {
    if (j > 0) p += step * glm::normalize(normal * std::max(0.0f, 1.0f - 0.3f * static_cast<float>(j)) + glm::vec3(0.0f, -0.4f, 0.0f));
    set.points.push_back(p);
  }
}

// Every point of every strand as formed at rest by the CPU reference of the formation passes.
std::vector<glm::vec4> formAtRest(const PreparedScene& prepared) {
  namespace reference = hs::compute::reference;
  const auto roots = reference::spiralRoots(prepared.layout, prepared.patch);
  const auto frames = reference::skeletonFrames(prepared.layout, roots);
  return reference::imitatorOffsets(prepared.layout, roots, frames);
}

struct SyntheticGroom {
  StrandSet strands;
  std::vector<glm::vec3> clusterRoots; // the first cluster's roots
};

SyntheticGroom syntheticGroom(const Head& head) {
  SyntheticGroom g;
  // Cluster of 5 around the crown, within 3 mm; the third is nearest their mean.
  const glm::vec3 crown = onSurface(head, {0.0f, 1.0f, 0.2f});
  const glm::vec3 offsets[5] = {{0.003f, 0, 0}, {-0.003f, 0, 0}, {0.0002f, 0, 0}, {0, 0, 0.003f}, {0, 0, -0.0025f}};
  for (const glm::vec3& o : offsets) {
    const glm::vec3 root = onSurface(head, crown + o - head.skull().center);
    g.clusterRoots.push_back(root);
    addStrand(g.strands, head, root, 6 + static_cast<std::uint32_t>(g.clusterRoots.size()));
  }
  addStrand(g.strands, head, onSurface(head, {1.0f, 0.6f, 0.0f}), 4);              // 5: alone on a side
  addStrand(g.strands, head, onSurface(head, {0.0f, 0.3f, 1.0f}) + glm::vec3(0, 0, 0.3f), 4); // 6: far
  const glm::vec3 nearRoot = onSurface(head, {-1.0f, 0.6f, 0.0f});
  addStrand(g.strands, head, nearRoot + 0.005f * head.gradient(nearRoot), 5);    // 7: 5 mm off: snapped
  g.strands.pointCounts.push_back(1);                                             // 8: a lone point
  g.strands.points.push_back(crown);
  addStrand(g.strands, head, onSurface(head, {0.0f, 0.5f, -1.0f}), 100, 0.003f);  // 9: resampled
  return g;
}

TEST(GroomImport, ClustersSnapsReportsAndResamples) {
  const auto head = makeProceduralHead();
  const SyntheticGroom groom = syntheticGroom(*head);
  GroomImportReport report;
  const std::vector<WispDesc> wisps = importGroom(groom.strands, *head, GroomImportOptions{}, report);
  EXPECT_EQ(report.strandsRead, 10u);
  EXPECT_EQ(report.strandsImported, 8u);
  EXPECT_EQ(report.tooShort, 1u);
  ASSERT_EQ(report.farRoots.size(), 1u);
  EXPECT_EQ(report.farRoots[0].strand, 6u);
  EXPECT_GT(report.farRoots[0].distance, 0.2f);
  EXPECT_EQ(report.snapped, 1u);
  EXPECT_NEAR(report.largestSnap, 0.005f, 0.001f);
  EXPECT_EQ(report.resampled, 1u);
  ASSERT_EQ(wisps.size(), 4u);
  EXPECT_EQ(report.largestWisp, 5u);

  // The crown cluster: its skeleton is the strand rooted nearest the cluster's mean root.
  const WispDesc& crown = wisps[0];
  ASSERT_TRUE(crown.imitators.has_value());
  EXPECT_EQ(crown.strandCount, 5u);
  EXPECT_EQ(crown.imitators->size(), 4u);
  EXPECT_EQ(crown.controlPoints.front().position, groom.clusterRoots[2]);
  EXPECT_EQ(crown.controlPoints.size(), 9u);
  EXPECT_EQ(crown.imitators->front().front(), groom.clusterRoots[0]);
  // The snapped root now lies on the head; the resampled strand has 64 points, its ends kept.
  const WispDesc& snapped = wisps[2];
  EXPECT_LT(std::abs(head->signedDistance(snapped.controlPoints.front().position)), 2e-4f);
  const WispDesc& resampled = wisps[3];
  EXPECT_EQ(resampled.controlPoints.size(), 64u);
  EXPECT_EQ(resampled.controlPoints.back().position, groom.strands.points.back());
}

TEST(GroomImport, UpAxisAndScaleApplyToTheStrands) {
  const auto head = makeProceduralHead();
  StrandSet strands;
  // A strand in millimetres, z up: the crown root is at (0, 0, top) in the file.
  const glm::vec3 root = onSurface(*head, {0.0f, 1.0f, 0.0f});
  const glm::vec3 tip = root + glm::vec3(0.0f, 0.0f, 0.05f);
  strands.pointCounts = {2};
  strands.points = {1000.0f * glm::vec3(root.x, -root.z, root.y), 1000.0f * glm::vec3(tip.x, -tip.z, tip.y)};
  GroomImportOptions options;
  options.scale = 0.001f;
  options.up = {0.0f, 0.0f, 1.0f};
  GroomImportReport report;
  const auto wisps = importGroom(strands, *head, options, report);
  ASSERT_EQ(wisps.size(), 1u);
  EXPECT_LT(glm::length(wisps[0].controlPoints[0].position - root), 1e-6f);
  EXPECT_LT(glm::length(wisps[0].controlPoints[1].position - tip), 1e-6f);
  EXPECT_EQ(report.snapped, 0u);

  options.scale = -1.0f;
  EXPECT_THROW(importGroom(strands, *head, options, report), ImportError);
}

TEST(GroomImport, AnImportedGroomIsRebuiltExactlyAtRest) {
  const auto head = makeProceduralHead();
  const SyntheticGroom groom = syntheticGroom(*head);
  Scene scene;
  GroomImportReport report;
  scene.wisps = importGroom(groom.strands, *head, GroomImportOptions{}, report);
  // Through the scene file and back, bit for bit.
  const Scene back = parseScene(sceneToJson(scene), "imported.json");
  ASSERT_EQ(back.wisps.size(), scene.wisps.size());
  for (std::size_t w = 0; w < scene.wisps.size(); ++w) {
    EXPECT_EQ(back.wisps[w].imitators, scene.wisps[w].imitators) << "wisp " << w;
    EXPECT_EQ(back.wisps[w].strandCount, scene.wisps[w].strandCount);
  }

  const PreparedScene prepared = prepareScene(back, "imported.json");
  const std::vector<glm::vec4> points = formAtRest(prepared);
  float worst = 0.0f;
  std::size_t compared = 0;
  for (const auto& s : prepared.layout.strands) {
    ASSERT_TRUE(s.flags & hs::gpu::kStrandExplicit);
    const WispDesc& w = back.wisps[s.wisp];
    std::vector<glm::vec3> given;
    if (s.imitatorIndex == 0)
      for (const auto& p : w.controlPoints) given.push_back(p.position);
    else
      given = (*w.imitators)[s.imitatorIndex - 1];
    ASSERT_EQ(given.size(), s.pointCount);
    for (std::uint32_t j = 0; j < s.pointCount; ++j, ++compared)
      worst = std::max(worst, glm::length(glm::vec3(points[s.firstPoint + j]) - given[j]));
  }
  EXPECT_EQ(compared, prepared.layout.strandPointCount);
  EXPECT_LT(worst, 1e-6f);
}

TEST(GroomImport, BangsImportsOntoItsHead) {
  const std::filesystem::path dir(HS_SHARED_DATA_DIR);
  if (!std::filesystem::exists(dir / "Bangs_100.hair") || !std::filesystem::exists(dir / "Bangs_head.ply"))
    GTEST_SKIP() << dir << " lacks Bangs_100.hair or Bangs_head.ply (third-party data in ../shared/data)";
  const StrandSet strands = readGroomFile(dir / "Bangs_100.hair");
  GroomImportOptions options;
  options.scale = 0.001f;
  options.up = {1.0f, 0.0f, 0.0f};
  options.front = glm::vec3(0.0f, -1.0f, 0.0f); // the face looks along -y in these files
  options.clusterRadius = 0.03f;
  options.rootTolerance = options.maxRootDistance; // keep every root where it is
  Scene scene;
  scene.head.kind = HeadDesc::Kind::Ply;
  scene.head.path = dir / "Bangs_head.ply";
  scene.head.scale = options.scale;
  scene.head.up = options.up;
  scene.head.front = options.front;
  const auto head = loadHead(scene.head);
  GroomImportReport report;
  scene.wisps = importGroom(strands, *head, options, report);
  EXPECT_EQ(report.strandsImported, 100u);
  EXPECT_TRUE(report.farRoots.empty());
  EXPECT_GT(report.largestWisp, 1u);
  EXPECT_LT(report.wisps, 100u);

  const PreparedScene prepared = prepareScene(scene, "bangs.json");
  EXPECT_EQ(prepared.layout.strandCount(), 100u);
  EXPECT_EQ(prepared.layout.strandPointCount, 1165u);
  // Every point of the file, in metres and turned to y up, comes back at rest.
  const std::vector<glm::vec4> points = formAtRest(prepared);
  std::vector<bool> used(100, false);
  float worst = 0.0f;
  std::size_t next = 0;
  for (std::size_t i = 0; i < strands.pointCounts.size(); next += strands.pointCounts[i], ++i) {
    const glm::vec3 p = strands.points[next];
    const glm::vec3 root = options.scale * glm::vec3(-p.z, p.x, -p.y);
    std::size_t match = 100;
    for (std::size_t s = 0; s < 100; ++s) {
      const auto& strand = prepared.layout.strands[s];
      if (!used[s] && strand.pointCount == strands.pointCounts[i] &&
          glm::length(glm::vec3(points[strand.firstPoint]) - root) < 1e-6f)
        match = s;
    }
    ASSERT_LT(match, 100u) << "file strand " << i << " has no formed strand";
    used[match] = true;
    for (std::uint32_t j = 0; j < strands.pointCounts[i]; ++j) {
      const glm::vec3 q = strands.points[next + j];
      const glm::vec3 expected = options.scale * glm::vec3(-q.z, q.x, -q.y);
      worst = std::max(worst, glm::length(glm::vec3(points[prepared.layout.strands[match].firstPoint + j]) - expected));
    }
  }
  EXPECT_LT(worst, 1e-6f);
}

TEST(ExplicitStrands, FollowedPointsRunAlongTheSkeleton) {
  const std::vector<glm::vec3> skeleton = {{0, 0, 0}, {0, -1, 0}, {0, -2, 0}, {0, -3, 0}, {0, -4, 0}};
  const std::vector<glm::vec3> strand = {{1, 0, 0}, {1, -0.4f, 0}, {1, -1.9f, 0}, {1, -2.0f, 0}, {1, -3.3f, 0}, {1, -4, 0}};
  EXPECT_EQ(followedSkeletonPoints(skeleton, strand), (std::vector<std::uint32_t>{0, 0, 2, 2, 3, 4}));
  const auto frames = skeletonRestFrames(skeleton, {1, 0, 0});
  const auto offsets = explicitOffsets(skeleton, frames, strand);
  EXPECT_EQ(glm::vec3(offsets[0]), strand[0]);
  for (std::size_t j = 1; j < strand.size(); ++j) {
    const auto s = static_cast<std::size_t>(offsets[j].w);
    const auto& f = frames[s];
    const glm::vec3 back = skeleton[s] + offsets[j].x * glm::vec3(f.normal) + offsets[j].y * glm::vec3(f.binormal) +
                           offsets[j].z * glm::vec3(f.tangent);
    EXPECT_LT(glm::length(back - strand[j]), 1e-6f) << "point " << j;
  }
}

TEST(ExplicitStrands, LayoutRefusesMalformedExplicitWisps) {
  CapturedWisp wisp;
  wisp.points = {{{0, 0, 0}}, {{0, -1, 0}}};
  std::vector<std::vector<glm::vec3>> imitators = {{{1, 0, 0}, {1, -1, 0}}};
  WispInput input{&wisp, WispStyle{}};
  input.explicitStrands = true;
  input.imitators = imitators;
  input.style.strandCount = 3;
  const auto message = [&] {
    try {
      buildHairLayout(std::span<const WispInput>(&input, 1), FormationSettings{});
    } catch (const LayoutError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(), "wisps[0]: an explicit wisp's strand count must be 1 + its 1 imitators, got 3");
  input.style.strandCount = 2;
  imitators[0].resize(1);
  input.imitators = imitators;
  EXPECT_EQ(message(), "wisps[0]: imitator 0 has 1 points, expected 2 to 64");
  imitators[0].assign(65, glm::vec3(0.0f));
  input.imitators = imitators;
  EXPECT_EQ(message(), "wisps[0]: imitator 0 has 65 points, expected 2 to 64");
  imitators[0] = {{1, 0, 0}, {1, -0.5f, 0}, {1, -1, 0}};
  input.imitators = imitators;
  const HairLayout layout = buildHairLayout(std::span<const WispInput>(&input, 1), FormationSettings{});
  ASSERT_EQ(layout.strands.size(), 2u);
  EXPECT_EQ(layout.strands[1].pointCount, 3u);
  EXPECT_EQ(layout.strands[1].renderPointCount, 9u);
  EXPECT_EQ(layout.explicitOffsets.size(), 5u);
  EXPECT_EQ(layout.strandPointCount, 5u);
}

std::string sceneError(const std::string& wispJson, const std::string& headJson = "{}") {
  try {
    parseScene(R"({"format": "hairsketch-scene", "version": 1, "head": )" + headJson + R"(, "wisps": [)" + wispJson + "]}",
               "scene.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExplicitStrands, SceneFieldsAreCheckedByName) {
  const std::string points = R"("controlPoints": [{"position": [0, 0.1, 0]}, {"position": [0, 0.05, 0.1]}])";
  EXPECT_EQ(sceneError("{" + points + R"(, "imitators": [[[0, 0.1, 0.01], [0, 0.05, 0.11]]]})"), "no error");
  EXPECT_EQ(sceneError("{" + points + R"(, "strands": 3, "imitators": [[[0, 0.1, 0.01], [0, 0.05, 0.11]]]})"),
            "scene.json: wisps[0].strands: expected 2 (the skeleton and its imitators), or no \"strands\", got 3");
  EXPECT_EQ(sceneError("{" + points + R"(, "imitators": [[[0, 0.1, 0.01]]]})"),
            "scene.json: wisps[0].imitators[0]: expected an array of 2 to 64 points [x,y,z], got an array of 1 element");
  EXPECT_EQ(sceneError("{" + points + R"(, "imitators": [[[0, 0.1, 0.01], [0, "a", 0]]]})"),
            "scene.json: wisps[0].imitators[0][1][1]: expected a finite number, got a string (\"a\")");
  EXPECT_EQ(sceneError(R"({"stroke": {"samples": [{"x": 1, "y": 2}, {"x": 3, "y": 4}]}, "imitators": []})"),
            "scene.json: wisps[0].imitators: expected imitators only on a wisp given by \"controlPoints\", got a stroke");
  EXPECT_EQ(sceneError("{" + points + "}", R"({"up": [0, 2, 0]})"),
            "scene.json: head.up: expected an axis: [0,1,0], [0,0,1], [1,0,0] or one of them negated, got [0, 2, 0]");
  EXPECT_EQ(sceneError("{" + points + "}", R"({"up": [0, 0, 1], "front": [0, 0, -1]})"),
            "scene.json: head.front: expected an axis perpendicular to \"up\", got [0, 0, -1]");
  EXPECT_EQ(sceneError("{" + points + "}", R"({"kind": "ply"})"),
            "scene.json: head.path: expected a path to a PLY file (required when kind is \"ply\"), got nothing");

  const Scene s = parseScene(R"({"format": "hairsketch-scene", "version": 1, "head": {"kind": "ply", "path": "h.ply", "up": [0, 0, -1]},
                                 "wisps": [{)" + points + R"(, "imitators": []}]})",
                             "scene.json");
  EXPECT_EQ(s.head.kind, HeadDesc::Kind::Ply);
  EXPECT_EQ(s.head.up, glm::vec3(0, 0, -1));
  ASSERT_TRUE(s.wisps[0].imitators.has_value());
  EXPECT_EQ(s.wisps[0].strandCount, 1u);
  const Scene back = parseScene(sceneToJson(s), "scene.json");
  EXPECT_EQ(back.head.kind, HeadDesc::Kind::Ply);
  EXPECT_EQ(back.head.up, s.head.up);
  EXPECT_EQ(back.head.front, glm::vec3(0, 1, 0)); // written resolved: a -z up looks along +y
  EXPECT_TRUE(back.wisps[0].imitators.has_value());
}

} // namespace
