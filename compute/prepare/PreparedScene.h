// A scene made ready for the GPU: its head loaded, the scalp patch fitted, every raw stroke replayed
// through StrokeCapture (the same code the live app runs under the pen), and the wisps packed into
// a HairLayout. A scene with key frames captures every key and follows its wisps as tracks
// (KeyFrameTimeline): the layout then holds one wisp per track, shown as it is at key 0.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "HairLayout.h"
#include "HeadDistanceField.h"
#include "Head.h"
#include "KeyFrameTimeline.h"
#include "ScalpPatch.h"
#include "Scene.h"
#include "StrokeCapture.h"

namespace hs::compute {

struct PreparedScene {
  std::unique_ptr<Head> head;
  ScalpPatch patch;
  std::vector<CapturedWisp> wisps;
  HairLayout layout;
  std::unique_ptr<HeadDistanceField> distance;   // the head's signed distance, sampled for the GPU
  gpu::GridGpu forceGrid{};                      // the GSFS grid around the head
  std::vector<gpu::ForceSegmentGpu> forceSegments; // every force stroke, lifted and cut at cell walls
  std::uint32_t forceFalloffCells = 0;             // physics.fieldFalloffCells
  std::optional<KeyFrameTimeline> keyFrames;      // set when the scene has key frames
};

std::unique_ptr<Head> loadHead(const HeadDesc& desc);

// Throws SceneError naming `sourceName` and the wisp ("scene.json: wisps[3].stroke: stroke starts
// off the scalp at pixel (412, 80)"), or HeadError for the head file.
PreparedScene prepareScene(const Scene& scene, const std::string& sourceName);
// As prepareScene, on a head already made instead of the one scene.head names (whose scalp options
// still apply), for a caller that prepares many scenes on one head (the fuzz targets, tests/fuzz).
PreparedScene prepareScene(const Scene& scene, const std::string& sourceName, std::unique_ptr<Head> head);

FormationSettings formationSettings(const Scene& scene);

} // namespace hs::compute
