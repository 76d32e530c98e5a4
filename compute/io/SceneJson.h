// What the scene reader and writer share: the JSON document type (ordered, so files keep a
// readable key order and unknown keys are reported in file order) and the reader's entry point,
// which the writer uses to validate what it is about to write.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "Scene.h"

namespace hs::compute {

using SceneJson = nlohmann::ordered_json;

// Throws SceneError naming `source` and the field for anything malformed or out of range.
Scene readSceneDocument(const SceneJson& document, const std::string& source);

} // namespace hs::compute
