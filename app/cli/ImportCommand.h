// `hairsketch import FILE --head HEAD --out SCENE.json`: a groom made elsewhere becomes a scene of
// wisps with explicit imitators (compute/io/GroomImport.h, docs/import.md).
#pragma once

#include <filesystem>
#include <string>

#include "GroomImport.h"

namespace hs::app {

struct ImportOptions {
  std::filesystem::path groom;  // .hair or .data
  std::filesystem::path head;   // .obj or .ply, in the groom's units and axes
  std::filesystem::path out;    // scene to write
  compute::GroomImportOptions groomOptions;
};

int runImport(const ImportOptions& options);

} // namespace hs::app
