#include "FrameReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>

#include <nlohmann/json.hpp>

#include "AtomicFile.h"

namespace hs::app {

namespace {

// The value at fraction q of the sorted values (nearest rank).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = std::ceil(q * static_cast<double>(v.size())) - 1.0;
  const auto i = static_cast<std::size_t>(std::clamp(rank, 0.0, static_cast<double>(v.size() - 1)));
  return v[i];
}

// {"pass": ms, ...}
nlohmann::json passObject(const std::vector<std::pair<std::string, double>>& passes) {
  nlohmann::json o = nlohmann::json::object();
  for (const auto& [name, ms] : passes) o[name] = ms;
  return o;
}

} // namespace

std::vector<PhaseSummary> FrameReport::summary() const {
  std::vector<std::string> phases;
  for (const FrameSample& s : mSamples)
    if (std::find(phases.begin(), phases.end(), s.phase) == phases.end()) phases.push_back(s.phase);
  std::vector<PhaseSummary> out;
  for (const std::string& phase : phases) {
    std::vector<const FrameSample*> in;
    for (const FrameSample& s : mSamples)
      if (s.phase == phase) in.push_back(&s);
    if (in.size() > 1) in.erase(in.begin());
    std::vector<double> ms, gpu, level, drawn, present, rest;
    std::size_t measured = 0;
    for (const FrameSample* s : in) {
      ms.push_back(s->frameMs);
      present.push_back(s->presentMs);
      rest.push_back(s->frameMs - s->presentMs);
      if (s->gpuMs > 0.0) gpu.push_back(s->gpuMs);
      level.push_back(s->level);
      drawn.push_back(static_cast<double>(s->strandsDrawn));
      if (s->measuredCompensation) ++measured;
    }
    PhaseSummary p;
    p.phase = phase;
    p.frames = in.size();
    p.medianMs = quantile(ms, 0.5);
    p.p95Ms = quantile(ms, 0.95);
    p.medianGpuMs = quantile(gpu, 0.5);
    p.medianPresentMs = quantile(present, 0.5);
    p.medianRestMs = quantile(rest, 0.5);
    std::vector<std::pair<std::string, std::vector<double>>> passes; // in the order they first ran
    for (const FrameSample* s : in)
      for (const auto& [name, passMs] : s->passMs) {
        auto it = std::find_if(passes.begin(), passes.end(), [&](const auto& q) { return q.first == name; });
        if (it == passes.end()) it = passes.insert(passes.end(), {name, {}});
        it->second.push_back(passMs);
      }
    for (const auto& [name, values] : passes) p.medianPassMs.emplace_back(name, quantile(values, 0.5));
    p.medianLevel = quantile(level, 0.5);
    p.lowestLevel = quantile(level, 0.0);
    p.medianStrandsDrawn = static_cast<std::uint64_t>(quantile(drawn, 0.5));
    p.measuredCompensationFrames = measured;
    out.push_back(p);
  }
  return out;
}

void FrameReport::print(std::ostream& out) const {
  char line[256];
  std::snprintf(line, sizeof(line), "%-12s %6s %10s %10s %8s %8s %10s %7s %9s\n", "phase", "frames", "median ms",
                "p95 ms", "fps", "p95 fps", "GPU ms", "level", "strands");
  out << line;
  for (const PhaseSummary& p : summary()) {
    std::snprintf(line, sizeof(line), "%-12s %6zu %10.1f %10.1f %8.1f %8.1f %10.1f %6.0f%% %9llu\n", p.phase.c_str(),
                  p.frames, p.medianMs, p.p95Ms, p.medianMs > 0 ? 1000.0 / p.medianMs : 0.0,
                  p.p95Ms > 0 ? 1000.0 / p.p95Ms : 0.0, p.medianGpuMs, 100.0 * p.medianLevel,
                  static_cast<unsigned long long>(p.medianStrandsDrawn));
    out << line;
    std::snprintf(line, sizeof(line), "  wall ms: present %.1f (GPU passes, copy, panels, presentation), the rest %.1f\n",
                  p.medianPresentMs, p.medianRestMs);
    out << line;
    if (p.medianPassMs.empty()) continue;
    out << "  GPU ms by pass:";
    for (const auto& [name, ms] : p.medianPassMs) {
      std::snprintf(line, sizeof(line), " %s %.1f", name.c_str(), ms);
      out << line;
    }
    out << "\n";
  }
}

void FrameReport::write(const std::filesystem::path& path) const {
  nlohmann::json j;
  j["phases"] = nlohmann::json::array();
  for (const PhaseSummary& p : summary())
    j["phases"].push_back({{"phase", p.phase},
                           {"frames", p.frames},
                           {"medianMs", p.medianMs},
                           {"p95Ms", p.p95Ms},
                           {"medianFps", p.medianMs > 0 ? 1000.0 / p.medianMs : 0.0},
                           {"p95Fps", p.p95Ms > 0 ? 1000.0 / p.p95Ms : 0.0},
                           {"medianGpuMs", p.medianGpuMs},
                           {"medianPresentMs", p.medianPresentMs},
                           {"medianRestMs", p.medianRestMs},
                           {"medianLevel", p.medianLevel},
                           {"lowestLevel", p.lowestLevel},
                           {"medianStrandsDrawn", p.medianStrandsDrawn},
                           {"measuredCompensationFrames", p.measuredCompensationFrames},
                           {"medianPassMs", passObject(p.medianPassMs)}});
  j["compensation"] = compensationJson(mCompensation);
  j["frames"] = nlohmann::json::array();
  for (const FrameSample& s : mSamples)
    j["frames"].push_back({{"phase", s.phase}, {"frameMs", s.frameMs}, {"gpuMs", s.gpuMs},
                           {"passMs", passObject(s.passMs)}, {"level", s.level}, {"strandsDrawn", s.strandsDrawn},
                           {"presentMs", s.presentMs}, {"measuredCompensation", s.measuredCompensation}});
  const std::string text = j.dump(2) + "\n";
  compute::writeFileAtomically(path, std::as_bytes(std::span<const char>(text.data(), text.size())));
}

nlohmann::json compensationJson(const std::optional<CompensationCurve>& curve) {
  if (!curve) return nullptr;
  nlohmann::json reduced = nlohmann::json::array();
  for (bool r : curve->reduced) reduced.push_back(r);
  return {{"levels", curve->levels}, {"pixels", curve->pixels}, {"reduced", reduced},
          {"pixelsPerUnit", curve->pixelsPerUnit}};
}

std::optional<CompensationCurve> compensationFromJson(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  CompensationCurve curve;
  try {
    curve.levels = j.at("levels").get<std::vector<float>>();
    curve.pixels = j.at("pixels").get<std::vector<float>>();
    for (const nlohmann::json& r : j.at("reduced")) curve.reduced.push_back(r.get<bool>());
    curve.pixelsPerUnit = j.at("pixelsPerUnit").get<float>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("a frame report's compensation: ") + e.what());
  }
  if (curve.levels.size() != curve.pixels.size() || curve.levels.size() != curve.reduced.size())
    throw std::runtime_error("a frame report's compensation: its levels, pixels and sizes differ in number");
  return curve;
}

} // namespace hs::app
