#include "BenchConfigs.h"

#include <algorithm>
#include <cstdint>

namespace hs::app {

namespace {

constexpr std::uint32_t kSweepPoints = 32;
// Strands per wisp in the sweeps, as in the demo (15,449 strands over 150 wisps): past that the
// Archimedes spiral carries imitators far from their skeleton and into the head, and the rows would
// measure a hairstyle nobody sketches.
constexpr std::uint64_t kSweepStrandsPerWisp = 100;

std::uint32_t sweepWisps(std::uint64_t strands) {
  return static_cast<std::uint32_t>(
      std::max<std::uint64_t>(std::min<std::uint64_t>(150, strands), strands / kSweepStrandsPerWisp));
}

std::string countName(std::uint64_t n) {
  if (n >= 1000000 && n % 1000000 == 0) return std::to_string(n / 1000000) + "M";
  if (n >= 1000 && n % 1000 == 0) return std::to_string(n / 1000) + "k";
  return std::to_string(n);
}

// The paper's Table 1: wisps, strands and the frame rate it measured.
struct Table1 {
  std::uint32_t wisps;
  std::uint64_t strands;
  double fps;
};
constexpr Table1 kTable1[] = {{50, 1250, 36.0}, {50, 5000, 24.0}, {100, 2000, 25.0}};

// Key frames (§4.2): each Table 1 configuration played over three keys (KeyFramePlayer), pure and
// as the hybrid with physics.
std::vector<BenchConfig> keyFrameConfigs(const BenchOptions& options) {
  std::vector<BenchConfig> out;
  for (const Table1& t : kTable1) {
    const std::string id = std::to_string(t.wisps) + "x" + std::to_string(t.strands);
    for (const float weight : {0.0f, 0.5f}) {
      BenchConfig c{"table1-" + id + (weight > 0.0f ? "-hybrid" : "-keyframes"), "table1", {t.wisps, t.strands, 0},
                    false, false, t.fps, ""};
      c.target = "compute >= 10x paper fps (" + std::to_string(static_cast<int>(10 * t.fps)) + ")";
      c.keyFrames = true;
      c.physicsWeight = weight;
      out.push_back(c);
    }
    if (options.quick) break;
  }
  return out;
}

} // namespace

// Every wisp swung at its tip, so the direction reverses at key 1 and slow-in/slow-out works there.
void addSwingKeys(compute::Scene& scene) {
  for (const float side : {1.0f, -1.0f}) {
    compute::KeyFrameDesc key;
    key.inbetweens = 23;
    std::vector<compute::WispDesc> wisps = scene.wisps;
    for (compute::WispDesc& w : wisps)
      for (std::size_t j = 1; j < w.controlPoints.size(); ++j)
        w.controlPoints[j].position.x +=
            side * 0.03f * static_cast<float>(j) / static_cast<float>(w.controlPoints.size() - 1);
    key.wisps = std::move(wisps);
    scene.keyFrames.keys.push_back(std::move(key));
  }
}

std::vector<BenchConfig> configurations(const BenchOptions& options) {
  std::vector<BenchConfig> out;
  for (const Table1& t : kTable1) {
    const std::string id = std::to_string(t.wisps) + "x" + std::to_string(t.strands);
    BenchConfig c{"table1-" + id, "table1", {t.wisps, t.strands, 0}, false, false, t.fps, ""};
    c.target = "compute >= 10x paper fps (" + std::to_string(static_cast<int>(10 * t.fps)) + ")";
    out.push_back(c);
    // A render row per strand primitive and level of detail, ribbons at full density first: every
    // row's picture is compared with theirs. Below full density the rows draw the widths measured
    // for their hairstyle and primitive (DensityCalibration); a third of the strands lies between
    // two of the levels measured.
    const std::vector<float> levels = options.quick ? std::vector<float>{1.0f} : std::vector<float>{1.0f, 0.5f, 0.33f, 0.25f};
    for (StrandPrimitive primitive : kStrandPrimitives)
      for (float level : levels) {
        if (options.primitive && *options.primitive != primitive) continue;
        std::string name = "render-" + id + "-" + std::string(primitiveName(primitive));
        if (level < 1.0f) name += "-" + std::to_string(static_cast<int>(level * 100.0f + 0.5f)) + "pct";
        BenchConfig r{name, "render", {t.wisps, t.strands, 0}, false, true, t.fps, ""};
        r.primitive = primitive;
        r.level = level;
        r.target = "rendered 1280x720 frame >= paper fps (" + std::to_string(static_cast<int>(t.fps)) + ")";
        out.push_back(r);
      }
    if (options.quick) break;
  }
  for (const BenchConfig& k : keyFrameConfigs(options)) out.push_back(k);

  std::vector<std::uint64_t> sweep = options.strands;
  if (sweep.empty())
    sweep = options.quick ? std::vector<std::uint64_t>{1000} : std::vector<std::uint64_t>{1000, 10000, 100000, 1000000};
  for (std::uint64_t n : sweep) {
    BenchConfig c{"strands-" + countName(n), "strands", {sweepWisps(n), n, kSweepPoints}, false, false, {}, ""};
    if (n == 100000) c.target = "compute >= 60 fps";
    out.push_back(c);
  }
  if (!options.quick)
    for (std::uint32_t points : {8u, 16u, 64u})
      out.push_back({"points-" + std::to_string(points), "points", {150, 10000, points}, false, false, {}, ""});

  const std::vector<std::uint64_t> full =
      options.quick ? std::vector<std::uint64_t>{1000} : std::vector<std::uint64_t>{10000, 50000, 100000};
  for (std::uint64_t n : full) {
    BenchConfig c{"full-" + countName(n), "full", {sweepWisps(n), n, kSweepPoints}, true, false, {}, ""};
    if (n == 50000) c.target = "60 Hz with stretch <= 1 %";
    if (n == 100000) c.target = "dynamics <= 8 ns per point per step";
    out.push_back(c);
  }
  if (!options.only.empty())
    std::erase_if(out, [&](const BenchConfig& c) { return c.name.find(options.only) == std::string::npos; });
  return out;
}

} // namespace hs::app
