#include "BenchCpuFrame.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <thread>

#include "HairBatches.h"
#include "HeadDistanceField.h"
#include "PreparedScene.h"
#include "Scene.h"
#include "Simulation.h"
#include "reference/CollisionReference.h"
#include "reference/DynamicsReference.h"
#include "reference/ForceFieldReference.h"
#include "reference/FormationReference.h"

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

BenchCpuFrame::BenchCpuFrame(const compute::HairBatches& batches, const compute::PreparedScene& prepared,
                             const compute::Scene& scene, float renderMargin, unsigned threads)
    : mField(*prepared.distance), mGrid(prepared.forceGrid), mSegments(prepared.forceSegments),
      mFalloffCells(scene.physics.fieldFalloffCells), mFrameSeconds(1.0f / scene.physics.frameRate),
      mRenderMargin(renderMargin), mThreads(std::max(1u, threads)) {
  for (const compute::HairBatches::Batch& batch : batches.batches()) {
    if (!batch.simulation) throw std::invalid_argument("the CPU baseline needs a scene with physics");
    const compute::HairLayout& layout = batch.scene.layout;
    for (const compute::WispRange& range : splitEvenly(layout, mThreads)) {
      Part part;
      part.layout = compute::sliceLayout(layout, range);
      part.model = compute::sliceModel(batch.simulation->model(), layout, range);
      part.roots = compute::reference::spiralRoots(part.layout, prepared.patch);
      mParts.push_back(std::move(part));
    }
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

  {
    const auto start = std::chrono::steady_clock::now();
    mForces = compute::reference::forceField(mGrid, mSegments, static_cast<float>(frame) * mFrameSeconds, mFalloffCells);
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    times.push_back({"force field", elapsed.count()});
  }
  timed("dynamics", [&](Part& p) {
    const float margin = p.model.params.collisionMargin;
    compute::reference::DynamicsEnvironment environment;
    if (p.model.params.useCollision) environment.pushOut = [&](glm::vec3 q) { return mField.pushOutside(q, margin); };
    environment.field = [&](glm::vec3 q) { return compute::reference::fieldForce(mGrid, mForces, q); };
    compute::reference::dynamicsStep(p.layout, p.model.rest, p.model.rootFrames, p.model.params, p.model.sweeps,
                                     environment, p.model.masses);
  });
  timed("reconstruct", [](Part& p) {
    compute::reference::reconstruct(p.layout, p.model.rest, p.model.rootFrames, p.model.masses, p.layout.controlPoints);
  });
  timed("skeleton frames", [](Part& p) { p.frames = compute::reference::skeletonFrames(p.layout, p.roots); });
  timed("imitator offsets",
        [](Part& p) { p.strandPoints = compute::reference::imitatorOffsets(p.layout, p.roots, p.frames); });
  timed("fuzziness", [](Part& p) { compute::reference::fuzziness(p.layout, p.strandPoints); });
  timed("spline expand", [](Part& p) { p.renderPoints = compute::reference::splineExpand(p.layout, p.strandPoints); });
  timed("head collision", [&](Part& p) {
    compute::reference::headCollision(p.layout.strands, p.renderPoints, mField, mRenderMargin);
  });
  return times;
}

} // namespace hs::app
