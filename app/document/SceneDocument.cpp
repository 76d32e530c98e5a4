#include "SceneDocument.h"
#include "SceneFile.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace hs::app {
namespace {

constexpr std::size_t kUndoLevels = 200;

void checkIndex(std::size_t index, std::size_t count) {
  if (index >= count)
    throw std::out_of_range("wisp " + std::to_string(index) + ": the hairstyle has " + std::to_string(count) +
                            " wisps");
}

} // namespace

SceneDocument::SceneDocument(compute::Scene scene, std::optional<std::filesystem::path> path,
                             std::filesystem::path recovery)
    : mScene(std::move(scene)), mPath(std::move(path)), mRecovery(std::move(recovery)) {}

void SceneDocument::change(const std::string& what) {
  mUndo.push_back({mScene, what});
  if (mUndo.size() > kUndoLevels) mUndo.erase(mUndo.begin());
  mRedo.clear();
}

void SceneDocument::markChanged() { ++mRevision; }

// The wisps the user draws on: the last key frame's, or the scene's when there are no key frames.
static std::vector<compute::WispDesc>* drawnOnWisps(compute::Scene& scene) {
  if (scene.keyFrames.keys.empty()) return &scene.wisps;
  compute::KeyFrameDesc& last = scene.keyFrames.keys.back();
  if (!last.wisps) {
    // An edit-based key becomes a whole hairstyle the moment it is drawn on in the app.
    last.wisps = compute::resolveKeyFrames(scene, "scene").back();
    last.replace.clear();
    last.remove.clear();
    last.add.clear();
  }
  return &*last.wisps;
}

void SceneDocument::addWisp(compute::WispDesc wisp) {
  change("draw wisp");
  drawnOnWisps(mScene)->push_back(std::move(wisp));
  markChanged();
}

void SceneDocument::removeWisp(std::size_t index) {
  checkIndex(index, drawnOnWisps(mScene)->size());
  change("delete wisp");
  drawnOnWisps(mScene)->erase(drawnOnWisps(mScene)->begin() + static_cast<std::ptrdiff_t>(index));
  markChanged();
}

void SceneDocument::setWispStrands(std::size_t index, std::uint32_t strands) {
  checkIndex(index, drawnOnWisps(mScene)->size());
  if (strands < 1 || strands > compute::kMaxStrandsPerWisp)
    throw std::out_of_range("strands: expected 1 to " + std::to_string(compute::kMaxStrandsPerWisp) + ", got " +
                            std::to_string(strands));
  change("change wisp style");
  (*drawnOnWisps(mScene))[index].strandCount = strands;
  markChanged();
}

void SceneDocument::replaceWisp(std::size_t index, compute::WispDesc wisp, const std::string& what) {
  checkIndex(index, drawnOnWisps(mScene)->size());
  change(what);
  (*drawnOnWisps(mScene))[index] = std::move(wisp);
  markChanged();
}

const std::vector<compute::WispDesc>& SceneDocument::editedWisps() const {
  if (mScene.keyFrames.keys.empty()) return mScene.wisps;
  if (!mScene.keyFrames.keys.back().wisps) {
    mResolved = compute::resolveKeyFrames(mScene, "scene").back();
    return mResolved;
  }
  return *mScene.keyFrames.keys.back().wisps;
}

void SceneDocument::addForceStroke(compute::ForceStrokeDesc stroke) {
  change("draw force stroke");
  mScene.forceStrokes.push_back(std::move(stroke));
  markChanged();
}

std::size_t SceneDocument::addKeyFrame(std::uint32_t inbetweens) {
  if (inbetweens < 1 || inbetweens > compute::kMaxInbetweens)
    throw std::out_of_range("in-between frames: expected 1 to " + std::to_string(compute::kMaxInbetweens) +
                            ", got " + std::to_string(inbetweens));
  change("add key frame");
  compute::KeyFrameDesc key;
  key.inbetweens = inbetweens; // no edits: a copy of the key before
  mScene.keyFrames.keys.push_back(std::move(key));
  markChanged();
  return mScene.keyFrames.keys.size();
}

std::size_t SceneDocument::copyKeyFrame(std::size_t key, std::uint32_t inbetweens) {
  if (key > mScene.keyFrames.keys.size())
    throw std::out_of_range("key frame " + std::to_string(key) + ": the timeline has keys 0 to " +
                            std::to_string(mScene.keyFrames.keys.size()));
  if (inbetweens < 1 || inbetweens > compute::kMaxInbetweens)
    throw std::out_of_range("in-between frames: expected 1 to " + std::to_string(compute::kMaxInbetweens) +
                            ", got " + std::to_string(inbetweens));
  compute::KeyFrameDesc copy;
  copy.inbetweens = inbetweens;
  copy.wisps = key == 0 ? mScene.wisps : compute::resolveKeyFrames(mScene, "scene").at(key);
  change("copy key frame " + std::to_string(key));
  mScene.keyFrames.keys.push_back(std::move(copy));
  markChanged();
  return mScene.keyFrames.keys.size();
}

bool SceneDocument::removeLastKeyFrame() {
  if (mScene.keyFrames.keys.empty()) return false;
  change("delete key frame");
  mScene.keyFrames.keys.pop_back();
  markChanged();
  return true;
}

void SceneDocument::setInbetweens(std::size_t key, std::uint32_t inbetweens) {
  if (key < 1 || key > mScene.keyFrames.keys.size())
    throw std::out_of_range("key frame " + std::to_string(key) + ": the timeline has keys 1 to " +
                            std::to_string(mScene.keyFrames.keys.size()));
  if (inbetweens < 1 || inbetweens > compute::kMaxInbetweens)
    throw std::out_of_range("in-between frames: expected 1 to " + std::to_string(compute::kMaxInbetweens) +
                            ", got " + std::to_string(inbetweens));
  change("change in-between frames");
  mScene.keyFrames.keys[key - 1].inbetweens = inbetweens;
  markChanged();
}

void SceneDocument::replace(compute::Scene scene, const std::string& what) {
  change(what);
  mScene = std::move(scene);
  markChanged();
}

bool SceneDocument::undo() {
  if (mUndo.empty()) return false;
  mRedo.push_back({mScene, mUndo.back().what});
  mScene = std::move(mUndo.back().before);
  mUndo.pop_back();
  markChanged();
  return true;
}

bool SceneDocument::redo() {
  if (mRedo.empty()) return false;
  mUndo.push_back({mScene, mRedo.back().what});
  mScene = std::move(mRedo.back().before);
  mRedo.pop_back();
  markChanged();
  return true;
}

void SceneDocument::save(const std::filesystem::path& path) {
  compute::saveScene(mScene, path);
  mPath = path;
  mSavedRevision = mRevision;
  std::error_code ignored;
  std::filesystem::remove(mRecovery, ignored);
  mRecoveredRevision = mRevision;
}

bool SceneDocument::autosave(std::chrono::steady_clock::time_point now, std::chrono::milliseconds interval) {
  if (!dirty() || mRevision == mRecoveredRevision) return false;
  if (interval.count() > 0 && now - mLastAutosave < interval) return false;
  std::error_code ignored;
  std::filesystem::create_directories(mRecovery.parent_path(), ignored);
  compute::saveScene(mScene, mRecovery);
  mRecoveredRevision = mRevision;
  mLastAutosave = now;
  return true;
}

void SceneDocument::close() {
  if (dirty()) {
    autosave(std::chrono::steady_clock::now(), std::chrono::milliseconds(0));
  } else {
    std::error_code ignored;
    std::filesystem::remove(mRecovery, ignored);
  }
}

std::filesystem::path defaultRecoveryPath(const std::optional<std::filesystem::path>& scenePath) {
  if (scenePath) {
    std::filesystem::path p = *scenePath;
    return p.replace_filename(p.stem().string() + ".recovery.json");
  }
  std::filesystem::path state;
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg) state = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) state = std::filesystem::path(home) / ".local/state";
  else state = std::filesystem::temp_directory_path();
  return state / "hairsketch" / "untitled.recovery.json";
}

} // namespace hs::app
