// `hairsketch bench`: a reproducible sweep of hairstyles through the per-frame GPU passes, with the
// CPU reference of the same frame and the device's bandwidth floor measured in the same run. The
// measurement (Bench.cpp) fills a BenchRun; BenchReport writes it as a table, JSON and CSV, and
// SvgPlot draws time against strand count.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "BenchWindow.h"
#include "HairRenderer.h"
#include "PictureQuality.h"

namespace hs::app {

struct DeviceOptions;

struct BenchOptions {
  bool quick = false;                        // a few seconds: the smallest rows, few frames
  std::optional<std::filesystem::path> json; // also write the run as JSON
  std::optional<std::filesystem::path> csv;  // ... and as CSV (one line per row and pass)
  std::optional<std::filesystem::path> plot; // ... and an SVG of time against strand count
  std::uint32_t frames = 0;                  // measured frames per row (0: 10, quick 3)
  std::uint32_t warmup = 0;                  // frames before measuring (0: 3, quick 1)
  std::uint32_t cpuFrames = 0;               // CPU frames per row (0: 3, quick 1)
  unsigned threads = 0;                      // CPU baseline threads (0: every hardware thread)
  bool noCpu = false;                        // skip the CPU baseline
  std::string only;                          // run only rows whose name contains this
  std::vector<std::uint64_t> strands;        // strand sweep (empty: 1k, 10k, 100k, 1M)
  // Variants for studies (every one still passes its lockstep test):
  std::optional<std::uint32_t> subSteps;          // physics.subSteps
  std::optional<std::uint32_t> iterations;        // physics.lengthIterations
  std::optional<std::uint32_t> samplesPerSegment; // render.samplesPerSegment
  std::optional<std::uint32_t> maxBindingMiB;     // split hair into batches below the device limit
  std::optional<std::uint32_t> workgroupSize;     // compute workgroup size (ComputePass::setWorkgroupSize)
  std::string collision = "sample";               // render-point collision: "sample" or "bound" (HeadCollisionPass)
  std::string formation = "fused";                // strand formation: "separate" or "fused" (WispFormation)
  std::optional<float> lineTolerance;             // lines: pixels a render point left out may lie off (LineDetail.h)
  std::string lineOcclusion = "on";               // lines: "on" leaves out the segments the head hides, "off" not
  // Render rows of this primitive only (none: a row for each, so they compare in one run).
  std::optional<StrandPrimitive> primitive;
};

// Throws std::invalid_argument naming the option for a value out of range.
void validateBenchOptions(const BenchOptions& options);
int runBench(const BenchOptions& options, const DeviceOptions& device);

struct BenchStat {
  double median = 0.0, min = 0.0, max = 0.0; // milliseconds
  double spreadPercent() const { return median > 0.0 ? 100.0 * (max - min) / median : 0.0; }
};

struct BenchPass {
  std::string name;
  BenchStat gpu;                 // over the measured frames, summed over batches
  std::uint64_t bytes = 0;       // compulsory traffic: every buffer element the pass reads or writes, once
  double floorRatio = 0.0;       // gpu.median / (bytes at the bandwidth floor)
  std::optional<double> cpuMs;   // CPU reference, median
  std::string limit;             // "bandwidth", "compute" or "dispatch"
};

struct BenchRow {
  std::string name;
  std::string group; // table1, render, strands, points, full
  std::uint32_t wisps = 0;
  std::uint64_t strands = 0;
  std::uint32_t pointsPerStrand = 0; // control points per strand (the longest, for sketched rows)
  std::uint64_t strandPoints = 0;
  std::uint64_t renderPoints = 0;
  std::uint64_t masses = 0;          // simulated points
  std::uint32_t subSteps = 0, iterations = 0;
  bool fullStrands = false;
  std::uint32_t batches = 0;
  std::uint64_t gpuBytes = 0; // device memory of the hair system's buffers
  std::vector<BenchPass> passes;
  // The passes the frame recorder says the measured frames record (Frame::passes), each once: what
  // `passes` must hold.
  std::vector<std::string> framePasses;
  BenchStat frame;            // whole frame, GPU
  std::optional<double> cpuFrameMs;
  std::optional<double> nsPerPointStep; // dynamics / (masses x sub-steps)
  std::optional<double> stretchPercent; // largest |segment / rest length - 1| after the frames
  std::optional<double> strandStretchPercent; // largest |formed strand length / its rest length - 1| after the frames
  std::optional<double> headDistance;   // smallest head distance of a render point (not a root) after the frames
  double renderMargin = 0.0;            // the render points' collision margin
  // Render rows: how the strands were drawn, the picture's passes (line strips and render) per
  // render point, and the picture of
  // the last frame against the ribbons' picture of the same frame (PictureQuality).
  std::string picture;
  std::optional<double> renderNsPerPoint;
  std::optional<PictureQuality> quality;
  std::string target;                   // what this row is held to ("" for none)
  std::optional<bool> met;
  std::string skipped;                  // why the row did not run ("" when it ran)
};

struct BenchRun {
  std::string device, driver, vulkanApi;
  std::uint32_t subgroupSize = 0;
  std::uint64_t maxStorageBufferRange = 0, heapBytes = 0, maxBindingBytes = 0;
  unsigned cpuThreads = 0;
  std::uint32_t workgroupSize = 0, subSteps = 0, iterations = 0, samplesPerSegment = 0; // the variant run
  std::uint32_t wispWorkgroupSize = 0; // of the per-wisp kernels
  std::string collision, formation;
  float lineTolerance = 0.0f;
  bool lineOcclusion = true;
  std::uint32_t frames = 0, warmup = 0, cpuFrames = 0;
  bool quick = false;
  std::uint64_t floorBytes = 0;
  BenchStat floorMs;
  double floorGBps = 0.0;
  // The host's own memory bandwidth: a C++ triad a[i] = b[i] + s c[i] on cpuThreads threads over
  // the same bytes as the copy kernel moves, so "x floor" can be read against both.
  std::uint64_t triadBytes = 0;
  BenchStat triadMs;
  double triadGBps = 0.0;
  // What a dispatch costs by itself: `dispatchCount` dispatches of one workgroup (a 1 KiB copy) in
  // one command buffer, back to back, each followed by a compute-to-compute barrier, and each
  // followed by a barrier and a timestamp; milliseconds per dispatch, median over the repeats.
  std::uint32_t dispatchCount = 0;
  double dispatchMs = 0.0, dispatchBarrierMs = 0.0, dispatchTimestampMs = 0.0;
  std::vector<BenchRow> rows;
  // The window's sessions (BenchWindow.h): none unless the run asked for them (wantsWindowRows).
  std::optional<WindowRows> window;
};

} // namespace hs::app
