// Scene files: versioned JSON (docs/scene-format.md) read with errors that name the file and the
// field, written atomically.
#pragma once

#include <filesystem>
#include <string>

#include "Scene.h"

namespace hs::compute {

// Throws SceneError for anything malformed or out of range. Names in messages use `path` as given.
// A relative head.path in the file is relative to the file's folder; loadScene returns it joined
// to that folder (so in memory it is relative to the working directory, or absolute).
Scene loadScene(const std::filesystem::path& path);
// As loadScene, from text; head.path is kept exactly as written. `sourceName` starts every message.
Scene parseScene(const std::string& jsonText, const std::string& sourceName);
// Validates first (a scene holding NaN or an out-of-range value is refused with the field's path,
// exactly as reading it back would refuse it), then writes atomically: a temporary file in the same
// folder, flushed and closed, then renamed over `path`; on any failure the previous file is
// untouched, the temporary is removed and SceneError is thrown. A relative head.path (relative to
// the working directory) is written relative to the new file's folder.
void saveScene(const Scene& scene, const std::filesystem::path& path);
// The file's text; validates like saveScene (messages start with "scene"), head.path as is.
std::string sceneToJson(const Scene& scene);

} // namespace hs::compute
