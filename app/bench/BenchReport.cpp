#include "BenchReport.h"

#include <cstdio>
#include <map>
#include <span>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "AtomicFile.h"
#include "Passes.h"
#include "SvgPlot.h"
#include "Thousands.h"

namespace hs::app {

namespace {

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), pattern, args...);
  return buffer;
}

double mib(std::uint64_t bytes) { return static_cast<double>(bytes) / (1024.0 * 1024.0); }

void write(const std::filesystem::path& path, const std::string& text) {
  compute::writeFileAtomically(path, std::as_bytes(std::span<const char>(text.data(), text.size())));
}

nlohmann::json statJson(const BenchStat& s) {
  return {{"medianMs", s.median}, {"minMs", s.min}, {"maxMs", s.max}, {"spreadPercent", s.spreadPercent()}};
}

template <typename T>
nlohmann::json optional(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// The real-time budget: how many full strands the largest full-strand row that ran would simulate
// (collision and GSFS on) at 60 Hz, its frame time scaled linearly to 1/60 s.
const BenchRow* budgetRow(const BenchRun& run) {
  const BenchRow* largest = nullptr;
  for (const BenchRow& r : run.rows)
    if (r.fullStrands && r.skipped.empty() && r.frame.median > 0.0 && (!largest || r.strands > largest->strands)) largest = &r;
  return largest;
}

std::uint64_t strandsAt60Hz(const BenchRow& row) {
  return static_cast<std::uint64_t>(static_cast<double>(row.strands) * (1000.0 / 60.0) / row.frame.median);
}

} // namespace

nlohmann::json qualityJson(const std::optional<PictureQuality>& q) {
  if (!q) return nullptr;
  return {{"coverage", q->coverage},
          {"ribbonCoverage", q->referenceCoverage},
          {"coverageError", q->coverageError()},
          {"meanColorDifference", q->meanColorDifference}};
}

nlohmann::json passMs(const std::vector<std::pair<std::string, double>>& passes) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, ms] : passes) j[name] = ms;
  return j;
}

// The window's rows: frame times on the wall clock, the level of detail the budget chose.
void printWindowRows(std::ostream& out, const WindowRows& window) {
  out << "\nwindow: the demo hairstyle at 1280x720, --lod auto --fps 30, no vsync (coverage and colour: the level's picture of the hairstyle at rest against the full ribbons')";
  if (!window.skipped.empty()) {
    out << ": skipped: " << window.skipped << "\n";
    return;
  }
  out << ", on " << window.display << "\n";
  out << format("  %-17s %6s %9s %7s %9s %7s %8s %11s %6s %9s %9s %7s  %s\n", "row", "frames", "median ms", "fps",
                "p95 ms", "p95 fps", "GPU ms", "present ms", "level", "strands", "coverage", "colour", "target");
  for (const WindowRow& r : window.rows) {
    out << format("  %-17s %6llu %9.1f %7.1f %9.1f %7.1f %8.1f %11.1f %5.0f%% %9s ", r.name.c_str(),
                  static_cast<unsigned long long>(r.frames), r.medianMs, r.medianMs > 0 ? 1000.0 / r.medianMs : 0.0,
                  r.p95Ms, r.p95Ms > 0 ? 1000.0 / r.p95Ms : 0.0, r.medianGpuMs, r.medianPresentMs,
                  100.0 * r.medianLevel, withThousands(r.strandsDrawn).c_str());
    if (r.quality)
      out << format("%+8.1f%% %7.3f  ", 100.0 * r.quality->coverageError(), r.quality->meanColorDifference);
    else
      out << format("%9s %7s  ", "-", "-");
    out << r.target << ": " << (r.met ? (*r.met ? "met" : "NOT met") : "n/a");
    if (r.medianLevel < 1.0) out << (r.measuredCompensation ? " (widths measured)" : " (widths unmeasured)");
    if (r.secondsToFullDensity) out << format(" (%.2f s)", *r.secondsToFullDensity);
    else if (r.phase == "settle") out << " (never reached)";
    out << "\n";
    if (r.medianPassMs.empty()) continue;
    out << "    GPU ms by pass:";
    for (const auto& [name, ms] : r.medianPassMs) out << format(" %s %.1f", name.c_str(), ms);
    out << "\n";
  }
}

void printBenchTable(std::ostream& out, const BenchRun& run) {
  out << "device: " << run.device << " (" << run.driver << "), Vulkan " << run.vulkanApi << ", subgroup "
      << run.subgroupSize << ", maxStorageBufferRange " << format("%.0f", mib(run.maxStorageBufferRange))
      << " MiB, heap " << format("%.0f", mib(run.heapBytes)) << " MiB\n";
  out << "frames: " << run.warmup << " warm-up + " << run.frames << " measured per row (GPU), " << run.cpuFrames
      << " (CPU reference, " << run.cpuThreads << " threads); batches split at "
      << format("%.0f", mib(run.maxBindingBytes)) << " MiB per binding\n";
  out << "variant: workgroup size " << run.workgroupSize << " (per-wisp kernels " << run.wispWorkgroupSize << "), " << run.subSteps << " sub-steps, " << run.iterations
      << " length iterations, " << run.samplesPerSegment << " render points per segment, collision "
      << run.collision << ", formation " << run.formation << ", line tolerance "
      << format("%.2f", run.lineTolerance) << " px, line occlusion " << (run.lineOcclusion ? "on" : "off") << "\n";
  out << format("bandwidth floor (copy kernel, %.0f MiB moved): %.3f ms median (%.3f-%.3f), %.1f GB/s\n",
                mib(run.floorBytes), run.floorMs.median, run.floorMs.min, run.floorMs.max, run.floorGBps);
  out << format("host memory (C++ triad, %u threads, %.0f MiB): %.3f ms median (%.3f-%.3f), %.1f GB/s; the copy "
                "floor is %.2fx of it\n",
                run.cpuThreads, mib(run.triadBytes), run.triadMs.median, run.triadMs.min, run.triadMs.max,
                run.triadGBps, run.triadGBps > 0.0 ? run.floorGBps / run.triadGBps : 0.0);
  out << format("dispatch overhead (%u one-workgroup dispatches in one command buffer): %.4f ms each alone, "
                "%.4f with a barrier after each, %.4f with a barrier and a timestamp\n\n",
                run.dispatchCount, run.dispatchMs, run.dispatchBarrierMs, run.dispatchTimestampMs);
  for (const BenchRow& r : run.rows) {
    out << format("%-16s %s wisps, %s strands x %u pts, %s render pts, %s masses, %u sub-steps x %u iterations%s\n",
                  r.name.c_str(), withThousands(r.wisps).c_str(), withThousands(r.strands).c_str(), r.pointsPerStrand,
                  withThousands(r.renderPoints).c_str(), withThousands(r.masses).c_str(), r.subSteps, r.iterations,
                  r.fullStrands ? ", full strands" : "");
    if (!r.skipped.empty()) {
      out << "  skipped: " << r.skipped << "\n\n";
      continue;
    }
    const double fps = r.frame.median > 0 ? 1000.0 / r.frame.median : 0.0;
    out << format("  frame %.3f ms (%.3f-%.3f, spread %.0f%%) = %.1f fps; %u batch%s, %.1f MiB GPU memory",
                  r.frame.median, r.frame.min, r.frame.max, r.frame.spreadPercent(), fps, r.batches,
                  r.batches == 1 ? "" : "es", mib(r.gpuBytes));
    if (r.cpuFrameMs) out << format("; CPU %.2f ms (%.1fx the GPU)", *r.cpuFrameMs, *r.cpuFrameMs / r.frame.median);
    out << "\n";
    if (r.nsPerPointStep || r.stretchPercent || r.headDistance) {
      out << " ";
      if (r.nsPerPointStep) out << format(" dynamics %.2f ns per point per step;", *r.nsPerPointStep);
      if (r.stretchPercent) out << format(" largest stretch %.3f %%;", *r.stretchPercent);
      if (r.strandStretchPercent) out << format(" formed strands %.4f %%;", *r.strandStretchPercent);
      if (r.headDistance)
        out << format(" closest render point %.3f mm from the head (render margin %.3f mm)", *r.headDistance * 1e3,
                      r.renderMargin * 1e3);
      out << "\n";
    }
    if (!r.picture.empty()) {
      out << "  picture: " << r.picture;
      if (r.renderNsPerPoint) out << format("; render %.1f ns per render point", *r.renderNsPerPoint);
      if (r.quality)
        out << format("; hair coverage %.2f%% (ribbons %.2f%%, %+.1f%%), mean colour difference %.3f",
                      100.0 * r.quality->coverage, 100.0 * r.quality->referenceCoverage,
                      100.0 * r.quality->coverageError(), r.quality->meanColorDifference);
      out << "\n";
    }
    if (!r.target.empty())
      out << "  target: " << r.target << ": " << (r.met ? (*r.met ? "met" : "NOT met") : "n/a") << "\n";
    out << format("    %-17s %9s %7s %9s %8s %9s %8s  %s\n", "pass", "GPU ms", "spread", "MB moved", "x floor",
                  "CPU ms", "CPU/GPU", "limit");
    for (const BenchPass& p : r.passes) {
      out << format("    %-17s %9.3f %6.0f%% %9.2f %8.1f ", p.name.c_str(), p.gpu.median, p.gpu.spreadPercent(),
                    static_cast<double>(p.bytes) / 1e6, p.floorRatio);
      if (p.cpuMs)
        out << format("%9.3f %8.1f", *p.cpuMs, *p.cpuMs / p.gpu.median);
      else
        out << format("%9s %8s", "-", "-");
      out << "  " << p.limit << "\n";
    }
    out << "\n";
  }
  if (const BenchRow* largest = budgetRow(run))
    out << format("real-time budget: %s full strands of %u points at 60 Hz (from %s: %.1f ms a frame for %s)\n",
                  withThousands(strandsAt60Hz(*largest)).c_str(), largest->pointsPerStrand, largest->name.c_str(),
                  largest->frame.median, withThousands(largest->strands).c_str());
  if (run.window) printWindowRows(out, *run.window);
}

void writeBenchJson(const std::filesystem::path& path, const BenchRun& run) {
  nlohmann::json j;
  j["format"] = "hairsketch-bench";
  j["version"] = 1;
  j["device"] = run.device;
  j["driver"] = run.driver;
  j["vulkanApi"] = run.vulkanApi;
  j["subgroupSize"] = run.subgroupSize;
  j["maxStorageBufferRange"] = run.maxStorageBufferRange;
  j["passTable"] = nlohmann::json::array();
  for (const compute::PassInfo& pass : compute::kPasses)
    j["passTable"].push_back({{"name", pass.name}, {"shader", pass.shader}});
  j["maxBindingBytes"] = run.maxBindingBytes;
  j["heapBytes"] = run.heapBytes;
  j["cpuThreads"] = run.cpuThreads;
  j["quick"] = run.quick;
  j["variant"] = {{"workgroupSize", run.workgroupSize},
                  {"wispWorkgroupSize", run.wispWorkgroupSize},
                  {"subSteps", run.subSteps},
                  {"lengthIterations", run.iterations},
                  {"samplesPerSegment", run.samplesPerSegment},
                  {"collision", run.collision},
                  {"formation", run.formation},
                  {"lineTolerancePixels", run.lineTolerance},
                  {"lineOcclusion", run.lineOcclusion}};
  j["frames"] = run.frames;
  j["warmupFrames"] = run.warmup;
  j["cpuFrames"] = run.cpuFrames;
  j["bandwidthFloor"] = {{"kernel", "bandwidth_copy"}, {"bytes", run.floorBytes}, {"time", statJson(run.floorMs)},
                         {"gbPerSecond", run.floorGBps}};
  if (const BenchRow* largest = budgetRow(run))
    j["realTimeBudget"] = {{"fullStrandsAt60Hz", strandsAt60Hz(*largest)}, {"fromRow", largest->name}};
  j["dispatchOverhead"] = {{"dispatches", run.dispatchCount},
                           {"msPerDispatch", run.dispatchMs},
                           {"msPerDispatchWithBarrier", run.dispatchBarrierMs},
                           {"msPerDispatchWithBarrierAndTimestamp", run.dispatchTimestampMs}};
  j["hostTriad"] = {{"threads", run.cpuThreads}, {"bytes", run.triadBytes}, {"time", statJson(run.triadMs)},
                    {"gbPerSecond", run.triadGBps}};
  j["rows"] = nlohmann::json::array();
  for (const BenchRow& r : run.rows) {
    nlohmann::json row = {{"name", r.name},
                          {"group", r.group},
                          {"device", run.device},
                          {"driver", run.driver},
                          {"wisps", r.wisps},
                          {"strands", r.strands},
                          {"pointsPerStrand", r.pointsPerStrand},
                          {"strandPoints", r.strandPoints},
                          {"renderPoints", r.renderPoints},
                          {"masses", r.masses},
                          {"subSteps", r.subSteps},
                          {"iterations", r.iterations},
                          {"fullStrands", r.fullStrands},
                          {"batches", r.batches},
                          {"gpuMemoryBytes", r.gpuBytes},
                          {"skipped", r.skipped.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.skipped)},
                          {"frame", statJson(r.frame)},
                          {"fps", r.frame.median > 0 ? 1000.0 / r.frame.median : 0.0},
                          {"cpuFrameMs", optional(r.cpuFrameMs)},
                          {"nsPerPointStep", optional(r.nsPerPointStep)},
                          {"stretchPercent", optional(r.stretchPercent)},
                          {"strandStretchPercent", optional(r.strandStretchPercent)},
                          {"headDistance", optional(r.headDistance)},
                          {"renderMargin", r.renderMargin},
                          {"picture", r.picture.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.picture)},
                          {"renderNsPerPoint", optional(r.renderNsPerPoint)},
                          {"quality", qualityJson(r.quality)},
                          {"target", r.target},
                          {"met", optional(r.met)}};
    row["framePasses"] = r.framePasses;
    row["passes"] = nlohmann::json::array();
    for (const BenchPass& p : r.passes)
      row["passes"].push_back({{"name", p.name},
                               {"gpu", statJson(p.gpu)},
                               {"bytes", p.bytes},
                               {"floorRatio", p.floorRatio},
                               {"cpuMs", optional(p.cpuMs)},
                               {"limit", p.limit}});
    j["rows"].push_back(row);
  }
  if (run.window) {
    nlohmann::json window = {{"display", run.window->display},
                             {"skipped", run.window->skipped.empty() ? nlohmann::json(nullptr)
                                                                     : nlohmann::json(run.window->skipped)}};
    window["rows"] = nlohmann::json::array();
    for (const WindowRow& r : run.window->rows)
      window["rows"].push_back({{"name", r.name},
                                {"phase", r.phase},
                                {"frames", r.frames},
                                {"medianMs", r.medianMs},
                                {"p95Ms", r.p95Ms},
                                {"medianFps", r.medianMs > 0 ? 1000.0 / r.medianMs : 0.0},
                                {"p95Fps", r.p95Ms > 0 ? 1000.0 / r.p95Ms : 0.0},
                                {"medianGpuMs", r.medianGpuMs},
                                {"medianPresentMs", r.medianPresentMs},
                                {"medianPassMs", passMs(r.medianPassMs)},
                                {"medianLevel", r.medianLevel},
                                {"lowestLevel", r.lowestLevel},
                                {"medianStrandsDrawn", r.strandsDrawn},
                                {"measuredCompensation", r.measuredCompensation},
                                {"secondsToFullDensity", optional(r.secondsToFullDensity)},
                                {"quality", qualityJson(r.quality)},
                                {"target", r.target},
                                {"met", optional(r.met)}});
    j["window"] = window;
  }
  write(path, j.dump(2) + "\n");
}

void writeBenchCsv(const std::filesystem::path& path, const BenchRun& run) {
  std::ostringstream csv;
  csv << "device,driver,row,group,wisps,strands,points_per_strand,render_points,masses,sub_steps,iterations,"
         "full_strands,batches,gpu_memory_bytes,pass,median_ms,min_ms,max_ms,bytes,floor_ratio,cpu_ms,limit\n";
  auto quoted = [](const std::string& s) {
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
  };
  for (const BenchRow& r : run.rows) {
    if (!r.skipped.empty()) continue;
    auto line = [&](const std::string& pass, const BenchStat& s, std::uint64_t bytes, double ratio,
                    const std::optional<double>& cpu, const std::string& limit) {
      csv << quoted(run.device) << "," << quoted(run.driver) << "," << r.name << "," << r.group << "," << r.wisps << ","
          << r.strands << "," << r.pointsPerStrand << "," << r.renderPoints << "," << r.masses << "," << r.subSteps
          << "," << r.iterations << "," << (r.fullStrands ? 1 : 0) << "," << r.batches << "," << r.gpuBytes << ","
          << quoted(pass) << "," << format("%.6f,%.6f,%.6f", s.median, s.min, s.max) << "," << bytes << ","
          << format("%.3f", ratio) << "," << (cpu ? format("%.6f", *cpu) : std::string()) << "," << limit << "\n";
    };
    for (const BenchPass& p : r.passes) line(p.name, p.gpu, p.bytes, p.floorRatio, p.cpuMs, p.limit);
    line("frame", r.frame, 0, 0.0, r.cpuFrameMs, "");
  }
  write(path, csv.str());
}

void writeBenchPlot(const std::filesystem::path& path, const BenchRun& run) {
  std::vector<PlotSeries> series;
  std::map<std::string, std::size_t> index;
  auto add = [&](const std::string& name, double x, double y) {
    auto [it, inserted] = index.try_emplace(name, series.size());
    if (inserted) series.push_back({name, {}});
    series[it->second].points.emplace_back(x, y);
  };
  for (const BenchRow& r : run.rows) {
    if (r.group != "strands" || !r.skipped.empty()) continue;
    const double x = static_cast<double>(r.strands);
    add("whole frame", x, r.frame.median);
    for (const BenchPass& p : r.passes) add(p.name, x, p.gpu.median);
    if (r.cpuFrameMs) add("CPU reference frame", x, *r.cpuFrameMs);
  }
  const PlotText text{"GPU time per pass against strand count (32 control points, physics on)",
                      run.device + " (" + run.driver + ")", "strands", "milliseconds per frame (median)"};
  write(path, svgLogLogPlot(text, series));
}

} // namespace hs::app
