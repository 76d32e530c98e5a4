// The scene being edited in the desktop app: every edit (a drawn wisp, a deletion, a style change, a
// force stroke, a key frame) is undoable and redoable, saves are atomic, and unsaved work is
// autosaved to a recovery file every few seconds and on exit, so a crash loses at most the last
// few seconds (docs/desktop.md).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "Scene.h"

namespace hs::app {

class SceneDocument {
public:
  // `path`: where the scene was loaded from and is saved to (none: untitled). `recovery`: the
  // recovery file (see defaultRecoveryPath()).
  SceneDocument(compute::Scene scene, std::optional<std::filesystem::path> path, std::filesystem::path recovery);

  const compute::Scene& scene() const { return mScene; }
  const std::optional<std::filesystem::path>& path() const { return mPath; }
  const std::filesystem::path& recoveryPath() const { return mRecovery; }
  // Increases with every change, undo and redo included: what the app rebuilds the hair on.
  std::uint64_t revision() const { return mRevision; }
  bool dirty() const { return mRevision != mSavedRevision; }

  // Edits. Each is one undo step named `what` ("draw wisp", ...). Indices out of range throw
  // std::out_of_range naming the wisp.
  void addWisp(compute::WispDesc wisp);
  void removeWisp(std::size_t index);
  void setWispStrands(std::size_t index, std::uint32_t strands);
  // Wisp `index` replaced by `wisp` (a style change: thickness, curves); one step named `what`.
  void replaceWisp(std::size_t index, compute::WispDesc wisp, const std::string& what);
  // The wisps strokes are drawn on: the last key frame's, or the scene's without key frames.
  const std::vector<compute::WispDesc>& editedWisps() const;
  void addForceStroke(compute::ForceStrokeDesc stroke);
  // A new key frame at the end of the timeline: a copy of the current hairstyle (the last key's
  // wisps), which later edits change. Returns the new key's index (1, 2, ...).
  std::size_t addKeyFrame(std::uint32_t inbetweens);
  // A new key frame at the end that is key `key`'s hairstyle (0 = the scene's wisps), so the
  // timeline can come back to an earlier pose. Returns the new key's index.
  std::size_t copyKeyFrame(std::size_t key, std::uint32_t inbetweens);
  // Removes the last key frame (key 1 or later). Returns false when there is none.
  bool removeLastKeyFrame();
  // n_ib of key `key` (1, 2, ...): the frames between the key before and it.
  void setInbetweens(std::size_t key, std::uint32_t inbetweens);
  // Replaces the whole scene (opening the recovery, say) as one undoable step.
  void replace(compute::Scene scene, const std::string& what);

  bool canUndo() const { return !mUndo.empty(); }
  bool canRedo() const { return !mRedo.empty(); }
  // The name of the step undo() / redo() would take back or do again; empty when none.
  std::string undoName() const { return mUndo.empty() ? std::string() : mUndo.back().what; }
  std::string redoName() const { return mRedo.empty() ? std::string() : mRedo.back().what; }
  bool undo();
  bool redo();

  // Atomic (saveScene): on failure the previous file is untouched, the document stays dirty and
  // compute::SceneError is thrown. Removes the recovery file once the work is safe.
  void save(const std::filesystem::path& path);
  // Writes the recovery file when there are unsaved changes not yet in it and `interval` has
  // passed since the last write (zero: now); returns whether it wrote.
  bool autosave(std::chrono::steady_clock::time_point now, std::chrono::milliseconds interval);
  // On a clean exit: unsaved work stays in the recovery file, saved work leaves none behind.
  void close();

private:
  struct Step {
    compute::Scene before;
    std::string what;
  };
  void change(const std::string& what);
  void markChanged();

  compute::Scene mScene;
  std::optional<std::filesystem::path> mPath;
  std::filesystem::path mRecovery;
  std::vector<Step> mUndo;
  std::vector<Step> mRedo;
  std::uint64_t mRevision = 0;
  std::uint64_t mSavedRevision = 0;
  std::uint64_t mRecoveredRevision = 0;
  std::chrono::steady_clock::time_point mLastAutosave{};
  mutable std::vector<compute::WispDesc> mResolved; // editedWisps() of an edit-based last key
};

// Where unsaved work of `scenePath` is kept: "NAME.recovery.json" beside the scene, or for an
// untitled scene "untitled.recovery.json" in $XDG_STATE_HOME/hairsketch (~/.local/state/hairsketch).
std::filesystem::path defaultRecoveryPath(const std::optional<std::filesystem::path>& scenePath);

} // namespace hs::app
