#include "BenchCpuFrame.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <thread>

#include "Frame.h"
#include "HairSlices.h"
#include "HeadDistanceField.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "Simulation.h"
#include "CollisionReference.h"
#include "DynamicsReference.h"
#include "ForceFieldReference.h"
#include "FormationReference.h"
#include "KeyFrameReference.h"
#include "KeyFramePlayer.h"

namespace hs::app {

namespace {

// Consecutive wisp ranges of roughly equal strand counts.
std::vector<compute::WispRange> splitEvenly(const compute::HairLayout& layout, unsigned parts) {
  std::vector<compute::WispRange> out;
  const std::uint64_t total = layout.strandCount();
  compute::WispRange range;
  std::uint64_t done = 0;
  for (std::uint32_t w = 0; w < layout.wispCount(); ++w) {
    done += layout.wisps[w].strandCount;
    ++range.count;
    if (done * parts >= total * (out.size() + 1) || w + 1 == layout.wispCount()) {
      out.push_back(range);
      range = {w + 1, 0};
    }
  }
  return out;
}

} // namespace

BenchCpuFrame::BenchCpuFrame(const compute::Frame& frame, const compute::PreparedScene& prepared,
                             const compute::Scene& scene, float renderMargin, unsigned threads)
    : mField(*prepared.distance), mGrid(prepared.forceGrid), mSegments(prepared.forceSegments),
      mFalloffCells(scene.physics.fieldFalloffCells), mFrameSeconds(1.0f / scene.physics.frameRate),
      mRenderMargin(renderMargin), mThreads(std::max(1u, threads)) {
  for (const compute::Frame::Batch& batch : frame.batches()) {
    if (!batch.simulation) throw std::invalid_argument("the CPU baseline needs a scene with physics");
    const compute::HairLayout& layout = batch.scene->layout;
    for (const compute::WispRange& range : splitEvenly(layout, mThreads)) {
      Part part;
      part.layout = compute::sliceLayout(layout, range);
      part.model = compute::sliceModel(batch.simulation->model(), layout, range);
      part.roots = compute::reference::spiralRoots(part.layout, prepared.patch);
      // The formation at rest, for the segment lengths every physics frame keeps (as the GPU's).
      part.strandPoints = compute::reference::imitatorOffsets(
          part.layout, part.roots, compute::reference::skeletonFrames(part.layout, part.roots));
      compute::reference::fuzziness(part.layout, part.strandPoints);
      compute::reference::walkStrands(part.layout, part.strandPoints, gpu::kLengthsRecord, part.restLengths, &mField,
                                      mRenderMargin);
      mParts.push_back(std::move(part));
    }
  }
}

BenchCpuFrame::BenchCpuFrame(const compute::PreparedScene& prepared, const compute::Scene& scene,
                             float renderMargin, unsigned threads)
    : mField(*prepared.distance), mGrid(prepared.forceGrid), mSegments(prepared.forceSegments),
      mFalloffCells(scene.physics.fieldFalloffCells), mFrameSeconds(1.0f / scene.physics.frameRate),
      mRenderMargin(renderMargin), mThreads(std::max(1u, threads)) {
  if (!prepared.keyFrames) throw std::invalid_argument("the key-frame CPU baseline needs a scene with key frames");
  mKeyScene = &prepared;
  mPhysics = scene.keyFrames.physicsWeight > 0.0f;
  const compute::HairLayout& layout = prepared.layout;
  const compute::KeyFrameTimeline& timeline = *prepared.keyFrames;
  for (const compute::WispRange& range : splitEvenly(layout, mThreads)) {
    Part part;
    part.layout = compute::sliceLayout(layout, range);
    const std::size_t nodes = part.layout.controlPoints.size();
    part.keyNodes.resize(std::size_t{timeline.keyCount()} * nodes);
    for (std::uint32_t k = 0; k < timeline.keyCount(); ++k)
      for (std::uint32_t t = 0; t < range.count; ++t) {
        const gpu::WispGpu& whole = layout.wisps[range.first + t];
        const gpu::WispGpu& sliced = part.layout.wisps[t];
        std::copy_n(timeline.keyNodes.begin() + static_cast<std::ptrdiff_t>(k * timeline.nodesPerKey + whole.firstControlPoint),
                    whole.controlPointCount,
                    part.keyNodes.begin() + static_cast<std::ptrdiff_t>(k * nodes + sliced.firstControlPoint));
      }
    for (std::uint32_t i = 0; i < timeline.transitionCount(); ++i)
      for (std::uint32_t t = 0; t < range.count; ++t) {
        gpu::KeyTransitionGpu k = timeline.transitions[std::size_t{i} * timeline.trackCount() + range.first + t];
        k.firstNode = part.layout.wisps[t].firstControlPoint;
        part.transitions.push_back(k);
      }
    if (mPhysics) part.model = compute::buildHybridModel(part.layout, scene.physics, scene.keyFrames.physicsWeight);
    if (mPhysics) part.model.params.useForceField = prepared.forceSegments.empty() ? 0u : 1u;
    mParts.push_back(std::move(part));
  }
}

std::vector<engine::PassTime> BenchCpuFrame::run(std::uint32_t frame) {
  std::vector<engine::PassTime> times;
  auto timed = [&](const char* name, const std::function<void(Part&)>& work) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    const unsigned count = std::min<unsigned>(mThreads, static_cast<unsigned>(mParts.size()));
    for (unsigned t = 0; t < count; ++t)
      pool.emplace_back([&, t] {
        for (std::size_t i = t; i < mParts.size(); i += count) work(mParts[i]);
      });
    for (std::thread& thread : pool) thread.join();
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    times.push_back({name, elapsed.count()});
  };

  if (mKeyScene) {
    const compute::KeyFrameTimeline& timeline = *mKeyScene->keyFrames;
    const compute::KeyFrameTimeline::Position at = timeline.at(frame);
    const float seconds = static_cast<float>(frame) * mFrameSeconds;
    timed("key frames", [&](Part& p) {
      compute::reference::interpolateKeyFrames(mKeyScene->patch, p.transitions, p.keyNodes, p.layout.wispCount(),
                                               at.transition, static_cast<std::uint32_t>(p.layout.controlPoints.size()),
                                               at.t, seconds, p.layout.controlPoints, p.layout.wisps);
    });
    if (mPhysics) // the hybrid's rest state, which the same kernel writes on the GPU
      timed("key frames", [](Part& p) {
        compute::reference::keyFrameTargets(p.layout.wisps, p.layout.controlPoints, p.model.rootFrames, p.model.masses,
                                            p.model.rest);
      });
  }
  if (mPhysics) {
    const auto start = std::chrono::steady_clock::now();
    mForces = compute::reference::forceField(mGrid, mSegments, static_cast<float>(frame) * mFrameSeconds, mFalloffCells);
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    times.push_back({"force field", elapsed.count()});
  }
  if (mPhysics) timed("dynamics", [&](Part& p) {
    const float margin = p.model.params.collisionMargin;
    compute::reference::DynamicsEnvironment environment;
    if (p.model.params.useCollision) environment.pushOut = [&](glm::vec3 q, glm::vec4& tangent) {
        return mField.stepOutside(q, margin, tangent);
      };
    environment.field = [&](glm::vec3 q) { return compute::reference::fieldForce(mGrid, mForces, q); };
    compute::reference::dynamicsStep(p.layout, p.model.rest, p.model.rootFrames, p.model.params, p.model.sweeps,
                                     environment, p.model.masses);
    compute::reference::reconstruct(p.layout, p.model.rest, p.model.rootFrames, p.model.masses, p.layout.controlPoints);
  });
  // Roots move in (u,v) between keys: placed again every key-frame frame.
  if (mKeyScene) timed("spiral roots", [&](Part& p) { p.roots = compute::reference::spiralRoots(p.layout, mKeyScene->patch); });
  timed("skeleton frames", [](Part& p) { p.frames = compute::reference::skeletonFrames(p.layout, p.roots); });
  timed("imitator offsets",
        [](Part& p) { p.strandPoints = compute::reference::imitatorOffsets(p.layout, p.roots, p.frames); });
  timed("fuzziness", [&](Part& p) { // and the walk along each strand, as the strand formation does
    compute::reference::fuzziness(p.layout, p.strandPoints);
    compute::reference::walkStrands(p.layout, p.strandPoints, p.restLengths.empty() ? gpu::kLengthsFree : gpu::kLengthsKeep,
                                    p.restLengths, &mField, mRenderMargin);
  });
  timed("spline expand", [](Part& p) { p.renderPoints = compute::reference::splineExpand(p.layout, p.strandPoints); });
  timed("head collision", [&](Part& p) {
    compute::reference::headCollision(p.layout.strands, p.renderPoints, mField, mRenderMargin);
  });
  return times;
}

} // namespace hs::app
