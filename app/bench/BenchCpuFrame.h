// The CPU baseline of `hairsketch bench`: the same physics frame as the GPU passes (force field,
// dynamics with its reconstruction of the control points, skeleton frames, imitator offsets,
// fuzziness, spline expansion, head collision), computed by the plain C++ references of reference/, with the wisps split
// over std::threads. Each pass is timed on the wall clock from the first thread's start to the
// last thread's end, so every GPU figure can be set beside the CPU's.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "GpuTimer.h"
#include "HairLayout.h"
#include "PhysicsModel.h"
#include "hair_shared.h"
#include "keyframe_shared.h"

namespace hs::compute {
class Frame;
class HeadDistanceField;
struct PreparedScene;
struct Scene;
} // namespace hs::compute

namespace hs::app {

class BenchCpuFrame {
public:
  // Takes the batches' layouts and physics models (so full-strand mode is the same hairstyle as on
  // the GPU) and splits each into `threads` parts of consecutive wisps.
  BenchCpuFrame(const compute::Frame& frame, const compute::PreparedScene& prepared,
                const compute::Scene& scene, float renderMargin, unsigned threads);

  // The key-frame frame of a prepared key-frame scene (KeyFramePlayer): the interpolation, in the
  // hybrid (physicsWeight > 0) the targets and the dynamics, then every formation pass.
  BenchCpuFrame(const compute::PreparedScene& prepared, const compute::Scene& scene, float renderMargin,
                unsigned threads);

  // Frame `frame` (physics: in order from 1, the roots were placed at construction); the
  // wall-clock time of each pass, named as the GPU passes are.
  std::vector<engine::PassTime> run(std::uint32_t frame);
  unsigned threads() const { return mThreads; }

private:
  struct Part {
    compute::HairLayout layout;
    compute::PhysicsModel model;
    std::vector<gpu::StrandRootGpu> roots;
    std::vector<gpu::FrameGpu> frames;
    std::vector<glm::vec4> strandPoints;
    std::vector<float> restLengths; // physics: every strand segment's length at rest, kept every frame
    std::vector<glm::vec4> renderPoints;
    std::vector<gpu::KeyTransitionGpu> transitions; // key frames: this part's tracks, rebased
    std::vector<gpu::ControlPointGpu> keyNodes;
  };

  const compute::PreparedScene* mKeyScene = nullptr; // set for a key-frame frame
  bool mPhysics = true;

  const compute::HeadDistanceField& mField;
  gpu::GridGpu mGrid;
  std::vector<gpu::ForceSegmentGpu> mSegments;
  std::uint32_t mFalloffCells;
  float mFrameSeconds;
  float mRenderMargin;
  unsigned mThreads;
  std::vector<Part> mParts;
  std::vector<glm::vec4> mForces;
};

} // namespace hs::app
