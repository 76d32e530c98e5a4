// USD text (`.usda`) export of strands: one BasisCurves prim of linear curves with per-point widths,
// and, for an animation, the points of every frame as time samples. Blender, Houdini and usdview
// read it; the layout is described in docs/formats.md.
#pragma once

#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>

#include "CyHairFile.h"

namespace hs::compute {

class UsdExportError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct UsdExportOptions {
  double framesPerSecond = 60.0; // timeCodesPerSecond; frame f is time code f
  double metersPerUnit = 1.0;    // scene units are metres
  std::string comment;           // the layer's doc string
};

// Writes `frames` (one StrandSet per animation frame, all with the same strands and point counts;
// a single frame is written without time samples) atomically. Widths are the thickness of each
// point, from frame 0 (a width does not change over time); an empty thickness writes none. Throws UsdExportError naming
// the path and the frame or point for frames that disagree, a non-finite value or no frames.
void writeUsda(std::span<const StrandSet> frames, const std::filesystem::path& path, const UsdExportOptions& options);

} // namespace hs::compute
