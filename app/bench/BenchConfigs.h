// The configurations `hairsketch bench` measures: the paper's Table 1 (skeletons simulated, as
// key frames, as the hybrid, rendered), the strand and points sweeps, full strands; and the key
// frames the key-frame rows swing the hairstyle through.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "Bench.h"
#include "Scene.h"
#include "SyntheticScene.h"

namespace hs::app {

struct BenchConfig {
  std::string name;
  std::string group;
  compute::SyntheticSpec spec;
  bool fullStrands = false;
  bool render = false;            // the whole frame drawn at 1280x720 (RenderedFrame)
  std::optional<double> paperFps; // Table 1 of the paper
  std::string target;
  bool keyFrames = false;         // the hairstyle swings right, then left, over three key frames
  float physicsWeight = 0.0f;     // > 0: the physics-key-frame hybrid
  StrandPrimitive primitive = StrandPrimitive::Ribbon; // of a render row
  float level = 1.0f;             // a render row's strand level of detail (HairRenderer::setLevel)
};

// Every row of a run, in order, as the options select them.
std::vector<BenchConfig> configurations(const BenchOptions& options);
// Keys 1 and 2 of a key-frame row: every wisp swung 3 cm to the right at its tip, then to the left.
void addSwingKeys(compute::Scene& scene);

} // namespace hs::app
