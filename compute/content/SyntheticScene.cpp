#include "SyntheticScene.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "hair_shared.h"

namespace hs::compute {

std::vector<CapturedPoint> resampleSkeleton(std::span<const CapturedPoint> points, std::uint32_t count) {
  if (points.size() < 2 || count < 2) throw std::invalid_argument("resampleSkeleton: needs at least 2 points in and out");
  std::vector<float> along(points.size(), 0.0f);
  for (std::size_t i = 1; i < points.size(); ++i)
    along[i] = along[i - 1] + glm::length(points[i].position - points[i - 1].position);
  const float total = along.back();
  std::vector<CapturedPoint> out;
  out.reserve(count);
  std::size_t segment = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    const float s = total * static_cast<float>(k) / static_cast<float>(count - 1);
    while (segment + 2 < points.size() && along[segment + 1] < s) ++segment;
    const float length = along[segment + 1] - along[segment];
    const float t = length > 0.0f ? std::clamp((s - along[segment]) / length, 0.0f, 1.0f) : 0.0f;
    const CapturedPoint& a = points[segment];
    const CapturedPoint& b = points[segment + 1];
    out.push_back({glm::mix(a.position, b.position, t), glm::mix(a.closeness, b.closeness, t),
                   glm::mix(a.fuzziness, b.fuzziness, t)});
  }
  out.front() = points.front(); // the root stays exactly on the patch
  out.back().position = points.back().position;
  return out;
}

Scene makeSyntheticScene(const Scene& base, std::span<const CapturedWisp> sketch, const SyntheticSpec& spec) {
  if (sketch.empty()) throw std::invalid_argument("synthetic scene: the sketch has no wisps");
  if (spec.wisps == 0) throw std::invalid_argument("synthetic scene: wisps: expected at least 1");
  if (spec.strands < spec.wisps)
    throw std::invalid_argument("synthetic scene: strands: expected at least one per wisp (" +
                                std::to_string(spec.wisps) + "), got " + std::to_string(spec.strands));
  if (spec.strands > kMaxSceneStrands)
    throw std::invalid_argument("synthetic scene: strands: at most " + std::to_string(kMaxSceneStrands) + ", got " +
                                std::to_string(spec.strands));
  if (spec.strands > std::uint64_t{spec.wisps} * kMaxStrandsPerWisp)
    throw std::invalid_argument("synthetic scene: strands: " + std::to_string(spec.strands) + " over " +
                                std::to_string(spec.wisps) + " wisps exceeds " + std::to_string(kMaxStrandsPerWisp) +
                                " per wisp");
  if (spec.pointsPerStrand != 0 && (spec.pointsPerStrand < 2 || spec.pointsPerStrand > gpu::kMaxControlPoints))
    throw std::invalid_argument("synthetic scene: points per strand: expected 2.." +
                                std::to_string(gpu::kMaxControlPoints) + ", got " +
                                std::to_string(spec.pointsPerStrand));

  Scene scene = base;
  scene.wisps.clear();
  scene.wisps.reserve(spec.wisps);
  const std::uint64_t perWisp = spec.strands / spec.wisps;
  const std::uint64_t remainder = spec.strands % spec.wisps;
  for (std::uint32_t i = 0; i < spec.wisps; ++i) {
    // Evenly over the sketch, so a few wisps still cover the whole head.
    const std::size_t source = static_cast<std::size_t>(std::uint64_t{i} * sketch.size() / spec.wisps) % sketch.size();
    const CapturedWisp& wisp = sketch[source];
    const WispDesc* style = source < base.wisps.size() ? &base.wisps[source] : nullptr;
    WispDesc desc = style ? *style : WispDesc{};
    desc.stroke.reset();
    desc.controlPoints =
        spec.pointsPerStrand == 0 ? wisp.points : resampleSkeleton(wisp.points, spec.pointsPerStrand);
    desc.rootUV = wisp.rootUV;
    desc.strandCount = static_cast<std::uint32_t>(perWisp + (i < remainder ? 1 : 0));
    desc.seed = desc.seed * 7919u + i;
    scene.wisps.push_back(std::move(desc));
  }
  return scene;
}

} // namespace hs::compute
