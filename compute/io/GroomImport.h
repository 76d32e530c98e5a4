// Turning a groom made elsewhere (strands as polylines: cyHair .hair, USC-HairSalon .data) into
// wisps the rest of hairsketch forms and animates: strands are clustered by root proximity, each
// cluster's skeleton is the strand rooted nearest the cluster's mean root, and every other strand of
// the cluster becomes an explicit imitator that keeps its exact points at rest and follows the
// skeleton when it moves. The rules are in docs/import.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "CyHairFile.h"
#include "Scene.h"

namespace hs::compute {

class Head;

class ImportError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct GroomImportOptions {
  float scale = 1.0f;            // file units -> scene units (0.001 for millimetres)
  glm::vec3 up{0.0f, 1.0f, 0.0f}; // the file's up axis, turned to +y
  std::optional<glm::vec3> front; // the file's front axis, turned to +z; none: defaultFront(up)
  float clusterRadius = 0.01f;   // scene units: roots within this of a wisp's first root join it
  float rootTolerance = 0.002f;  // roots within this of the head surface are kept exactly
  float maxRootDistance = 0.02f; // roots farther from the surface than this are reported and skipped
  float thicknessRoot = 0.0012f; // strand width, scene units
  float thicknessTip = 0.0004f;
};

struct FarRoot {
  std::size_t strand;   // index in the file
  float distance;       // signed distance of the root to the head, scene units
};

struct GroomImportReport {
  std::size_t strandsRead = 0;
  std::size_t strandsImported = 0;
  std::size_t wisps = 0;
  std::size_t largestWisp = 0;     // strands in the largest wisp
  std::size_t tooShort = 0;        // strands of fewer than 2 points, skipped
  std::size_t resampled = 0;       // strands of more than kMaxControlPoints points, resampled
  std::size_t snapped = 0;         // roots moved onto the head surface
  float largestSnap = 0.0f;        // scene units
  std::vector<FarRoot> farRoots;   // strands skipped because their roots are far from the head
};

// A groom file by its extension: ".hair" (cyHair) or ".data" (USC-HairSalon). Throws HairFileError.
StrandSet readGroomFile(const std::filesystem::path& path);

// The wisps of `strands` (file units and axes) over `head` (already in scene units and axes).
// Throws ImportError for options out of range or when no strand is left to import.
std::vector<WispDesc> importGroom(const StrandSet& strands, const Head& head, const GroomImportOptions& options,
                                  GroomImportReport& report);

} // namespace hs::compute
