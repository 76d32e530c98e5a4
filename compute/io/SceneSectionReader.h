// The sections of a scene file, each read by one member of one reader object (the scene's style is
// read first and kept, as the defaults of every wisp's own style). SceneReader.cpp reads the scene
// and its head, capture, render, physics, force-stroke and key-frame settings; WispReader.cpp the
// wisps with their strokes, cameras and style curves. Internal to compute/io: SceneFile.h is the
// interface.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "JsonFieldReader.h"
#include "ParameterRanges.h"
#include "Scene.h"

namespace hs::compute {

// A style curve's output and gamma; the same for the scene's style and a wisp's own.
struct CurveRanges {
  ParameterRange outputMin;
  ParameterRange outputMax;
  ParameterRange gamma;
};

class SceneSectionReader : public JsonFieldReader {
public:
  using JsonFieldReader::JsonFieldReader;

  Scene scene(const SceneJson& root) const;

  HeadDesc head(const SceneJson& v, const std::string& path) const;
  CaptureOptions capture(const SceneJson& v, const std::string& path) const;
  RenderDesc render(const SceneJson& v, const std::string& path) const;
  PhysicsDesc physics(const SceneJson& v, const std::string& path) const;
  ForceStrokeDesc forceStroke(const SceneJson& v, const std::string& path) const;
  KeyFrameDesc keyFrame(const SceneJson& v, const std::string& path) const;
  KeyFrameTimelineDesc keyFrames(const SceneJson& v, const std::string& path) const;

  Camera camera(const SceneJson& v, const std::string& path) const;
  StyleCurve curve(const SceneJson& v, const std::string& path, const CurveRanges& ranges, StyleCurve c) const;
  // Curves not given keep those of `base`.
  StyleMapping style(const SceneJson& v, const std::string& path, StyleMapping base) const;
  Stroke stroke(const SceneJson& v, const std::string& path) const;
  std::vector<CapturedPoint> controlPoints(const SceneJson& v, const std::string& path) const;
  std::vector<std::vector<glm::vec3>> imitators(const SceneJson& v, const std::string& path) const;
  WispDesc wisp(const SceneJson& v, const std::string& path) const;
  std::vector<WispDesc> wispList(const SceneJson& v, const std::string& path) const;

private:
  mutable StyleMapping mSceneStyle; // read before the wisps, for their own style's defaults
};

} // namespace hs::compute
