#include "BenchMeasure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Buffer.h"
#include "Context.h"
#include "HairBuffers.h"
#include "HeadDistanceField.h"
#include "WispFormation.h"
#include "Passes.h"
#include "Simulation.h"
#include "hair_shared.h"

namespace hs::app {

BenchStat statOf(std::vector<double> values) {
  BenchStat s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.min = values.front();
  s.max = values.back();
  return s;
}

double medianOf(std::vector<double> values) { return statOf(std::move(values)).median; }

void mergePassOrder(const std::vector<std::string>& names, std::vector<std::string>& order) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::find(order.begin(), order.end(), names[i]) != order.end()) continue;
    auto before = order.end();
    for (std::size_t j = i + 1; j < names.size() && before == order.end(); ++j)
      before = std::find(order.begin(), order.end(), names[j]);
    order.insert(before, names[i]);
  }
}

void accumulate(const std::vector<engine::PassTime>& times, std::vector<std::string>& order,
                std::map<std::string, std::vector<double>>& samples) {
  std::map<std::string, double> frame;
  std::vector<std::string> names;
  for (const engine::PassTime& t : times) {
    names.push_back(t.name);
    frame[t.name] += t.milliseconds;
  }
  mergePassOrder(names, order);
  for (const auto& [name, ms] : frame) samples[name].push_back(ms);
}

std::map<std::string, std::uint64_t> passBytes(const compute::Frame& frame, const compute::PreparedScene& prepared) {
  std::map<std::string, std::uint64_t> bytes;
  for (const compute::PassInfo& pass : compute::kPasses)
    for (const compute::Frame::Batch& b : frame.batches())
      bytes[std::string(pass.name)] += compute::passBytes(pass.pass, b.scene->layout, prepared, frame.hybrid());
  return bytes;
}

std::vector<std::string> passNames(const compute::Frame& frame, std::uint64_t first, std::uint64_t last,
                                   std::span<const compute::Pass> picture) {
  std::vector<std::string> order;
  for (std::uint64_t f = first; f <= last; ++f) {
    std::vector<std::string> names;
    for (compute::Pass p : frame.passes(f)) names.emplace_back(compute::passName(p));
    mergePassOrder(names, order);
  }
  for (compute::Pass p : picture) order.emplace_back(compute::passName(p));
  return order;
}

double stretchPercent(const engine::Context& context, const compute::Frame& frame) {
  double worst = 0.0;
  for (const compute::Frame::Batch& b : frame.batches()) {
    if (!b.simulation) continue;
    const auto masses = engine::readBufferAs<gpu::MassGpu>(context, b.simulation->buffers().masses);
    const auto& rest = b.simulation->model().rest;
    for (const gpu::WispGpu& w : b.scene->layout.wisps)
      for (std::uint32_t j = 1; j < w.controlPointCount; ++j) {
        const std::uint32_t i = w.firstControlPoint + j;
        const double restLength = rest[i].target.w;
        if (restLength <= 0.0) continue;
        const double length = glm::length(glm::vec3(masses[i].position) - glm::vec3(masses[i - 1].position));
        worst = std::max(worst, std::abs(length / restLength - 1.0));
      }
  }
  return 100.0 * worst;
}

std::optional<double> strandStretchPercent(const engine::Context& context, const compute::Frame& frame) {
  std::optional<double> worst;
  for (const compute::Frame::Batch& b : frame.batches()) {
    if (!b.formation->keepsLengths()) continue;
    const auto points = engine::readBufferAs<glm::vec4>(context, b.formation->buffers().strandPoints);
    const auto rest = engine::readBufferAs<float>(context, b.formation->buffers().strandRestLengths);
    for (const gpu::StrandGpu& s : b.scene->layout.strands) {
      double length = 0.0, restLength = 0.0;
      for (std::uint32_t j = 1; j < s.pointCount; ++j) {
        const std::uint32_t i = s.firstPoint + j;
        length += glm::length(glm::vec3(points[i]) - glm::vec3(points[i - 1]));
        restLength += rest[i];
      }
      if (restLength > 0.0) worst = std::max(worst.value_or(0.0), 100.0 * std::abs(length / restLength - 1.0));
    }
  }
  return worst;
}

HeadClearance closestToHead(const compute::Frame::Batch& batch, const std::vector<glm::vec4>& points,
                            const compute::HeadDistanceField& field) {
  HeadClearance closest;
  const auto& strands = batch.scene->layout.strands;
  for (std::uint32_t i = 0; i < strands.size(); ++i)
    for (std::uint32_t k = 1; k < strands[i].renderPointCount; ++k) {
      const glm::vec3 p(points[strands[i].firstRenderPoint + k]);
      const double d = field.distance(p);
      if (d < closest.distance) closest = {d, strands[i].wisp, i, strands[i].imitatorIndex, k, p};
    }
  return closest;
}

HeadClearance closestToHead(const engine::Context& context, const compute::Frame& frame,
                            const compute::HeadDistanceField& field) {
  HeadClearance closest;
  for (const compute::Frame::Batch& b : frame.batches()) {
    const HeadClearance c = closestToHead(b, b.formation->buffers().readRenderPoints(context), field);
    if (c.distance < closest.distance) closest = c;
  }
  return closest;
}

} // namespace hs::app
