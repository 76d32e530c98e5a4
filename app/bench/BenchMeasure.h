// What a bench row measures from the frames of a run: statistics of the samples, per-pass times
// summed over batches, the bytes each pass must move (Passes.h), the pass list the frame recorder
// says it records, and the stretch of the simulated segments.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "Bench.h"
#include "Frame.h"
#include "GpuTimer.h"

namespace hs::compute {
class HeadDistanceField;
}

namespace hs::engine {
class Context;
}

namespace hs::app {

BenchStat statOf(std::vector<double> values);
double medianOf(std::vector<double> values);
// Merges one frame's pass names into `order`: a name not in it yet goes before the next of the
// frame's names that is (a pass some frames skip, as the force field while no stroke acts, keeps its
// place in the frame).
void mergePassOrder(const std::vector<std::string>& names, std::vector<std::string>& order);
// Adds one frame's pass times (summed over batches) to `samples`; `order` keeps the passes in their
// frames' order (mergePassOrder).
void accumulate(const std::vector<engine::PassTime>& times, std::vector<std::string>& order,
                std::map<std::string, std::vector<double>>& samples);
// Compulsory bytes of each pass over every batch of `frame`.
std::map<std::string, std::uint64_t> passBytes(const compute::Frame& frame, const compute::PreparedScene& prepared);
// The names of the passes the measured frames `first`..`last` of `frame` record, each once in
// their frames' order (batches repeat them), then the picture's passes (RenderedFrame::picturePasses).
std::vector<std::string> passNames(const compute::Frame& frame, std::uint64_t first, std::uint64_t last,
                                   std::span<const compute::Pass> picture);
// Largest |segment / rest length - 1| over every simulated segment, in percent (reads the masses).
double stretchPercent(const engine::Context& context, const compute::Frame& frame);
// Largest |length / rest length - 1| of a formed strand's control points, in percent, over the
// batches that keep their strands' rest lengths (WispFormation::keepsLengths); none: nullopt.
std::optional<double> strandStretchPercent(const engine::Context& context, const compute::Frame& frame);
// The render point but a root closest to the head after the frame's last recorded frame: its
// sampled distance (scene units; infinity when there is none) and where it is.
struct HeadClearance {
  double distance = std::numeric_limits<double>::infinity();
  std::uint32_t wisp = 0, strand = 0, imitator = 0, point = 0; // the strand's index in its batch
  glm::vec3 position{0.0f};
};
// Of one batch, from its render points as read back; then of every batch, reading each back once.
HeadClearance closestToHead(const compute::Frame::Batch& batch, const std::vector<glm::vec4>& points,
                            const compute::HeadDistanceField& field);
HeadClearance closestToHead(const engine::Context& context, const compute::Frame& frame,
                            const compute::HeadDistanceField& field);
inline double smallestHeadDistance(const engine::Context& context, const compute::Frame& frame,
                                   const compute::HeadDistanceField& field) {
  return closestToHead(context, frame, field).distance;
}

} // namespace hs::app
