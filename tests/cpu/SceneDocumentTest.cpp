// The desktop app's document: undo and redo of every edit, saves that never damage the previous
// file, and the recovery file that keeps unsaved work.
#include <chrono>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "SceneDocument.h"
#include "SceneFile.h"

namespace hs::app {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

compute::WispDesc wispAt(float x) {
  compute::WispDesc w;
  w.rootUV = glm::vec2(0.5f, 0.5f);
  w.controlPoints = {{{x, 0.1f, 0.0f}, 0.001f, 0.0f}, {{x, 0.0f, 0.05f}, 0.001f, 0.0f}};
  return w;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("hs-doc-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                               "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(SceneDocument, UndoesAndRedoesEveryEdit) {
  TempDir dir;
  SceneDocument doc(compute::Scene{}, std::nullopt, dir.path / "r.json");
  EXPECT_FALSE(doc.canUndo());
  doc.addWisp(wispAt(0.0f));
  doc.addWisp(wispAt(0.01f));
  doc.setWispStrands(1, 7);
  compute::WispDesc thick = doc.scene().wisps[0];
  thick.thicknessRoot = 0.003f;
  doc.replaceWisp(0, thick, "change wisp style");
  EXPECT_FLOAT_EQ(doc.editedWisps()[0].thicknessRoot, 0.003f);
  ASSERT_TRUE(doc.undo());
  EXPECT_FLOAT_EQ(doc.scene().wisps[0].thicknessRoot, compute::WispDesc{}.thicknessRoot);
  ASSERT_TRUE(doc.redo());
  doc.removeWisp(0);
  compute::ForceStrokeDesc force;
  force.stroke.samples.resize(2);
  doc.addForceStroke(force);
  ASSERT_EQ(doc.scene().wisps.size(), 1u);
  EXPECT_EQ(doc.scene().wisps[0].strandCount, 7u);
  EXPECT_EQ(doc.undoName(), "draw force stroke");
  const std::uint64_t before = doc.revision();
  ASSERT_TRUE(doc.undo()); // the force stroke
  EXPECT_TRUE(doc.scene().forceStrokes.empty());
  EXPECT_GT(doc.revision(), before);
  ASSERT_TRUE(doc.undo()); // the deletion
  ASSERT_EQ(doc.scene().wisps.size(), 2u);
  ASSERT_TRUE(doc.undo()); // the thickness
  EXPECT_FLOAT_EQ(doc.scene().wisps[0].thicknessRoot, compute::WispDesc{}.thicknessRoot);
  ASSERT_TRUE(doc.undo()); // the strand count
  EXPECT_EQ(doc.scene().wisps[1].strandCount, 100u);
  EXPECT_EQ(doc.redoName(), "change wisp style");
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(doc.scene().wisps[1].strandCount, 7u);
  // A new edit drops what could be redone.
  doc.addWisp(wispAt(0.02f));
  EXPECT_FALSE(doc.canRedo());
  EXPECT_THROW(doc.removeWisp(9), std::out_of_range);
  EXPECT_THROW(doc.setWispStrands(0, 0), std::out_of_range);
}

TEST(SceneDocument, KeyFramesAreCopiesThatLaterStrokesChange) {
  TempDir dir;
  SceneDocument doc(compute::Scene{}, std::nullopt, dir.path / "r.json");
  doc.addWisp(wispAt(0.0f));
  EXPECT_EQ(doc.addKeyFrame(12), 1u);
  doc.addWisp(wispAt(0.01f)); // drawn on key 1, not on key 0
  EXPECT_EQ(doc.scene().wisps.size(), 1u);
  const auto keys = compute::resolveKeyFrames(doc.scene(), "doc");
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[1].size(), 2u);
  ASSERT_TRUE(doc.undo());
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.scene().keyFrames.keys.empty());
  EXPECT_THROW(doc.addKeyFrame(0), std::out_of_range);
}

TEST(SceneDocument, AKeyFrameCanBeCopiedToTheEnd) {
  TempDir dir;
  SceneDocument doc(compute::Scene{}, std::nullopt, dir.path / "r.json");
  doc.addWisp(wispAt(0.0f));
  doc.addKeyFrame(10);
  doc.addWisp(wispAt(0.01f)); // key 1 has two wisps
  doc.addKeyFrame(10);
  doc.removeWisp(0);          // key 2 has the second only
  EXPECT_EQ(doc.copyKeyFrame(0, 7), 3u);
  EXPECT_EQ(doc.copyKeyFrame(1, 5), 4u);
  const auto keys = compute::resolveKeyFrames(doc.scene(), "doc");
  ASSERT_EQ(keys.size(), 5u);
  ASSERT_EQ(keys[2].size(), 1u);
  ASSERT_EQ(keys[3].size(), 1u); // back to key 0
  EXPECT_FLOAT_EQ(keys[3][0].controlPoints[0].position.x, 0.0f);
  ASSERT_EQ(keys[4].size(), 2u); // key 1 again
  EXPECT_EQ(doc.scene().keyFrames.keys[2].inbetweens, 7u);
  // Later strokes change the copy, not the key it came from.
  doc.addWisp(wispAt(0.02f));
  const auto after = compute::resolveKeyFrames(doc.scene(), "doc");
  EXPECT_EQ(after[1].size(), 2u);
  EXPECT_EQ(after[4].size(), 3u);
  EXPECT_EQ(doc.undoName(), "draw wisp");
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.undoName(), "copy key frame 1");
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(doc.scene().keyFrames.keys.size(), 3u);
  EXPECT_THROW(doc.copyKeyFrame(9, 5), std::out_of_range);
  EXPECT_THROW(doc.copyKeyFrame(0, 0), std::out_of_range);
  EXPECT_EQ(doc.scene().keyFrames.keys.size(), 3u); // refused copies change nothing
}

TEST(SceneDocument, AFailedSaveKeepsThePreviousFileAndTheWork) {
  TempDir dir;
  const fs::path file = dir.path / "scene.json";
  SceneDocument doc(compute::Scene{}, file, dir.path / "scene.recovery.json");
  doc.addWisp(wispAt(0.0f));
  doc.save(file);
  EXPECT_FALSE(doc.dirty());
  std::ifstream in(file);
  const std::string saved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  doc.addWisp(wispAt(0.01f));
  compute::WispDesc bad = wispAt(0.02f);
  bad.controlPoints[1].position.x = std::numeric_limits<float>::quiet_NaN();
  doc.addWisp(bad);
  EXPECT_THROW(doc.save(file), compute::SceneError);
  EXPECT_TRUE(doc.dirty());
  std::ifstream again(file);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()), saved);
  EXPECT_THROW(doc.save(dir.path / "no" / "such" / "folder.json"), compute::SceneError);
}

TEST(SceneDocument, AutosavesUnsavedWorkAndCleansUpAfterASave) {
  TempDir dir;
  const fs::path recovery = dir.path / "state" / "untitled.recovery.json";
  SceneDocument doc(compute::Scene{}, std::nullopt, recovery);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(doc.autosave(t0, 1000ms)); // nothing to keep
  doc.addWisp(wispAt(0.0f));
  EXPECT_TRUE(doc.autosave(t0 + 2000ms, 1000ms));
  EXPECT_EQ(compute::loadScene(recovery).wisps.size(), 1u);
  EXPECT_FALSE(doc.autosave(t0 + 2100ms, 1000ms)); // no change since
  doc.addWisp(wispAt(0.01f));
  EXPECT_FALSE(doc.autosave(t0 + 2200ms, 1000ms)); // too soon
  EXPECT_TRUE(doc.autosave(t0 + 3100ms, 1000ms));
  EXPECT_EQ(compute::loadScene(recovery).wisps.size(), 2u);
  doc.close(); // unsaved: the recovery stays
  EXPECT_TRUE(fs::exists(recovery));
  doc.save(dir.path / "done.json");
  EXPECT_FALSE(fs::exists(recovery));
}

TEST(SceneDocument, RecoveryFilesLiveBesideTheSceneOrInTheStateFolder) {
  EXPECT_EQ(defaultRecoveryPath(fs::path("/tmp/hair/bob.json")), fs::path("/tmp/hair/bob.recovery.json"));
  EXPECT_EQ(defaultRecoveryPath(std::nullopt).filename(), "untitled.recovery.json");
}

} // namespace
} // namespace hs::app
