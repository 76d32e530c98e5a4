#include "PreparedScene.h"

#include <cmath>
#include <string>

#include "ForceField.h"
#include "HeadFile.h"

namespace hs::compute {

std::unique_ptr<Head> loadHead(const HeadDesc& desc) {
  if (desc.kind == HeadDesc::Kind::Obj) return loadObjHead(desc.path, desc.scale, desc.up, desc.front);
  if (desc.kind == HeadDesc::Kind::Ply) return loadPlyHead(desc.path, desc.scale, desc.up, desc.front);
  return makeProceduralHead();
}

FormationSettings formationSettings(const Scene& scene) {
  FormationSettings settings;
  settings.spiralStepRadians = scene.spiralStepDegrees * 3.14159265358979f / 180.0f;
  settings.fuzzinessRadius = scene.fuzzinessRadius;
  settings.samplesPerSegment = scene.render.samplesPerSegment;
  return settings;
}

namespace {

std::vector<CapturedWisp> captureWisps(const std::vector<WispDesc>& descs, const StrokeCapture& capture,
                                       const ScalpPatch& patch, const Head& head, const CaptureOptions& options,
                                       const std::string& prefix) {
  std::vector<CapturedWisp> wisps;
  wisps.reserve(descs.size());
  for (std::size_t i = 0; i < descs.size(); ++i) {
    const WispDesc& desc = descs[i];
    const std::string where = prefix + "wisps[" + std::to_string(i) + "]";
    if (desc.stroke) {
      try {
        // A wisp with its own curves is captured with them (the same head, patch and options).
        wisps.push_back(desc.style ? StrokeCapture(head, patch, *desc.style, options).capture(*desc.stroke)
                                   : capture.capture(*desc.stroke));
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
    // An imported wisp's root was checked against the head itself on import; the patch only gives it
    // its (u,v) and the normal its frames start from.
    if (!std::isfinite(distance) || (!desc.imitators && distance > 0.25f * head.skull().radius))
      throw SceneError(where + ".controlPoints[0]: the root is " + std::to_string(distance) +
                       " scene units from the scalp patch; a root must lie on the scalp");
    if (!desc.imitators) wisp.points.front().position = onPatch;
    wisps.push_back(std::move(wisp));
  }
  return wisps;
}

WispStyle styleOf(const WispDesc& d) {
  return WispStyle{d.strandCount, d.thicknessRoot, d.thicknessTip, d.thicknessJitter, d.seed};
}

} // namespace

PreparedScene prepareScene(const Scene& scene, const std::string& sourceName) {
  return prepareScene(scene, sourceName, loadHead(scene.head));
}

PreparedScene prepareScene(const Scene& scene, const std::string& sourceName, std::unique_ptr<Head> head) {
  ScalpPatch patch = ScalpPatch::fit(*head, scene.head.scalp);
  const StrokeCapture capture(*head, patch, scene.style, scene.capture);

  std::vector<CapturedWisp> wisps = captureWisps(scene.wisps, capture, patch, *head, scene.capture, sourceName + ": ");
  HairLayout layout;
  std::optional<KeyFrameTimeline> keyFrames;
  try {
    if (scene.keyFrames.enabled()) {
      if (scene.physics.fullStrands)
        throw SceneError(sourceName + ": physics.fullStrands: key-frame scenes simulate their skeletons only");
      for (std::size_t i = 0; i < scene.wisps.size(); ++i)
        if (scene.wisps[i].imitators)
          throw SceneError(sourceName + ": wisps[" + std::to_string(i) +
                           "].imitators: key-frame scenes take sketched wisps, not imported ones");
      const std::vector<std::vector<WispDesc>> keyDescs = resolveKeyFrames(scene, sourceName);
      for (std::size_t k = 1; k < keyDescs.size(); ++k)
        for (std::size_t i = 0; i < keyDescs[k].size(); ++i)
          if (keyDescs[k][i].imitators)
            throw SceneError(sourceName + ": key " + std::to_string(k) + ", wisp " + std::to_string(i) +
                             ": imitators: key-frame scenes take sketched wisps, not imported ones");
      std::vector<std::vector<KeyedWisp>> keys(keyDescs.size());
      for (std::size_t k = 0; k < keyDescs.size(); ++k) {
        std::vector<CapturedWisp> captured =
            k == 0 ? wisps
                   : captureWisps(keyDescs[k], capture, patch, *head, scene.capture,
                                  sourceName + ": key " + std::to_string(k) + ": ");
        for (std::size_t i = 0; i < captured.size(); ++i)
          keys[k].push_back({std::move(captured[i]), styleOf(keyDescs[k][i])});
      }
      std::vector<std::uint32_t> inbetweens;
      for (const KeyFrameDesc& k : scene.keyFrames.keys) inbetweens.push_back(k.inbetweens);
      KeyFrameSetup setup = buildKeyFrameTimeline(keys, inbetweens, scene.keyFrames.dragNoise, scene.keyFrames.seed,
                                                  scene.keyFrames.matchDistance, formationSettings(scene));
      wisps = std::move(setup.restWisps);
      layout = std::move(setup.layout);
      keyFrames = std::move(setup.timeline);
    } else {
      std::vector<WispInput> inputs;
      inputs.reserve(wisps.size());
      for (std::size_t i = 0; i < wisps.size(); ++i) {
        inputs.push_back({&wisps[i], styleOf(scene.wisps[i])});
        if (const auto& imitators = scene.wisps[i].imitators) {
          inputs.back().explicitStrands = true;
          inputs.back().imitators = *imitators;
          inputs.back().rootNormal = patch.normal(wisps[i].rootUV);
        }
      }
      layout = buildHairLayout(inputs, formationSettings(scene));
    }
  } catch (const LayoutError& e) {
    throw SceneError(sourceName + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw SceneError(sourceName + ": keyFrames: " + e.what());
  }
  PreparedScene prepared{std::move(head), std::move(patch), std::move(wisps), std::move(layout), nullptr, {}, {}, 0,
                         std::move(keyFrames)};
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
  prepared.forceFalloffCells = scene.physics.fieldFalloffCells;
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
