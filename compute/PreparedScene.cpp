#include "PreparedScene.h"

#include <cmath>
#include <string>

#include "ForceField.h"

namespace hs::compute {

std::unique_ptr<Head> loadHead(const HeadDesc& desc) {
  if (desc.kind == HeadDesc::Kind::Obj) return loadObjHead(desc.path, desc.scale);
  return makeProceduralHead();
}

FormationSettings formationSettings(const Scene& scene) {
  FormationSettings settings;
  settings.spiralStepRadians = scene.spiralStepDegrees * 3.14159265358979f / 180.0f;
  settings.fuzzinessRadius = scene.fuzzinessRadius;
  settings.samplesPerSegment = scene.render.samplesPerSegment;
  return settings;
}

PreparedScene prepareScene(const Scene& scene, const std::string& sourceName) {
  std::unique_ptr<Head> head = loadHead(scene.head);
  ScalpPatch patch = ScalpPatch::fit(*head, scene.head.scalp);
  const StrokeCapture capture(*head, patch, scene.style, scene.capture);

  std::vector<CapturedWisp> wisps;
  wisps.reserve(scene.wisps.size());
  for (std::size_t i = 0; i < scene.wisps.size(); ++i) {
    const WispDesc& desc = scene.wisps[i];
    const std::string where = sourceName + ": wisps[" + std::to_string(i) + "]";
    if (desc.stroke) {
      try {
        wisps.push_back(capture.capture(*desc.stroke));
      } catch (const CaptureError& e) {
        throw SceneError(where + ".stroke: " + e.what());
      }
      continue;
    }
    if (desc.controlPoints.size() < 2) throw SceneError(where + ".controlPoints: expected at least 2 points");
    CapturedWisp wisp;
    wisp.points = desc.controlPoints;
    wisp.rootUV = desc.rootUV ? *desc.rootUV : patch.closestUV(desc.controlPoints.front().position);
    // The root lives on the patch (§3.1): snap the first point onto it.
    const glm::vec3 onPatch = patch.position(wisp.rootUV);
    const float distance = glm::length(onPatch - wisp.points.front().position);
    if (!std::isfinite(distance) || distance > 0.25f * head->skull().radius)
      throw SceneError(where + ".controlPoints[0]: the root is " + std::to_string(distance) +
                       " scene units from the scalp patch; a root must lie on the scalp");
    wisp.points.front().position = onPatch;
    wisps.push_back(std::move(wisp));
  }

  std::vector<WispInput> inputs;
  inputs.reserve(wisps.size());
  for (std::size_t i = 0; i < wisps.size(); ++i) {
    const WispDesc& d = scene.wisps[i];
    inputs.push_back({&wisps[i], WispStyle{d.strandCount, d.thicknessRoot, d.thicknessTip, d.thicknessJitter, d.seed}});
  }
  HairLayout layout;
  try {
    layout = buildHairLayout(inputs, formationSettings(scene));
  } catch (const LayoutError& e) {
    throw SceneError(sourceName + ": " + e.what());
  }
  PreparedScene prepared{std::move(head), std::move(patch), std::move(wisps), std::move(layout), nullptr, {}, {}};
  try {
    prepared.distance = std::make_unique<HeadDistanceField>(*prepared.head, static_cast<int>(scene.physics.distanceResolution));
  } catch (const std::invalid_argument& e) {
    throw SceneError(sourceName + ": physics.distanceResolution: " + e.what());
  }
  try {
    prepared.forceGrid = forceGrid(*prepared.head, scene.physics.fieldResolution);
  } catch (const std::invalid_argument& e) {
    throw SceneError(sourceName + ": physics.fieldResolution: " + e.what());
  }
  for (std::size_t i = 0; i < scene.forceStrokes.size(); ++i) {
    try {
      const auto segments = liftForceStroke(scene.forceStrokes[i], *prepared.head, prepared.forceGrid);
      prepared.forceSegments.insert(prepared.forceSegments.end(), segments.begin(), segments.end());
    } catch (const std::invalid_argument& e) {
      throw SceneError(sourceName + ": forceStrokes[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return prepared;
}

} // namespace hs::compute
