#include "GroomImport.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <unordered_map>

#include "Head.h"
#include "UpAxis.h"
#include "UscHairFile.h"
#include "hair_shared.h"

namespace hs::compute {

namespace {

// `points` resampled to `count` points evenly spaced along its length, ends kept.
std::vector<glm::vec3> resample(const std::vector<glm::vec3>& points, std::size_t count) {
  std::vector<double> along(points.size(), 0.0);
  for (std::size_t j = 1; j < points.size(); ++j)
    along[j] = along[j - 1] + static_cast<double>(glm::length(points[j] - points[j - 1]));
  std::vector<glm::vec3> out;
  out.reserve(count);
  out.push_back(points.front());
  std::size_t segment = 0;
  for (std::size_t k = 1; k + 1 < count; ++k) {
    const double target = along.back() * static_cast<double>(k) / static_cast<double>(count - 1);
    while (segment + 2 < points.size() && along[segment + 1] < target) ++segment;
    const double length = along[segment + 1] - along[segment];
    const float t = length > 0.0 ? static_cast<float>((target - along[segment]) / length) : 0.0f;
    out.push_back(glm::mix(points[segment], points[segment + 1], std::clamp(t, 0.0f, 1.0f)));
  }
  out.push_back(points.back());
  return out;
}

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); }; // wraps, no overflow
    return static_cast<std::size_t>(u(k.x) * 73856093u ^ u(k.y) * 19349663u ^ u(k.z) * 83492791u);
  }
};

} // namespace

StrandSet readGroomFile(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".hair") return readCyHair(path);
  if (extension == ".data") return readUscHair(path);
  throw HairFileError(path.string() + ": expected a groom file ending in .hair (cyHair) or .data (USC-HairSalon), got \"" +
                      extension + "\"");
}

std::vector<WispDesc> importGroom(const StrandSet& strands, const Head& head, const GroomImportOptions& options,
                                  GroomImportReport& report) {
  const auto positive = [](float v) { return std::isfinite(v) && v > 0.0f; };
  if (!positive(options.scale)) throw ImportError("--scale: expected a positive finite number");
  if (!isAxis(options.up)) throw ImportError("--up: expected an axis (x, y, z, -x, -y or -z)");
  const glm::vec3 front = options.front ? *options.front : defaultFront(options.up);
  if (!isAxis(front) || glm::dot(front, options.up) != 0.0f)
    throw ImportError("--front: expected an axis perpendicular to --up");
  if (!positive(options.clusterRadius)) throw ImportError("--cluster-radius: expected a positive length");
  if (!(options.rootTolerance >= 0.0f) || !positive(options.maxRootDistance) ||
      options.rootTolerance > options.maxRootDistance)
    throw ImportError("--root-tolerance and --max-root-distance: expected 0 <= tolerance <= max distance");
  if (!positive(options.thicknessRoot) || !positive(options.thicknessTip))
    throw ImportError("thickness: expected positive widths");

  report = {};
  report.strandsRead = strands.pointCounts.size();
  // Strands in scene units and axes, roots snapped; skipped ones left empty.
  std::vector<std::vector<glm::vec3>> kept;
  std::size_t next = 0;
  for (std::size_t s = 0; s < strands.pointCounts.size(); ++s) {
    const std::size_t n = strands.pointCounts[s];
    std::vector<glm::vec3> points;
    points.reserve(n);
    for (std::size_t j = 0; j < n; ++j) {
      const glm::vec3 scaled = strands.points[next + j] * options.scale;
      if (!std::isfinite(scaled.x) || !std::isfinite(scaled.y) || !std::isfinite(scaled.z)) {
        std::ostringstream what;
        what << "strand " << s << ", point " << j << ": (" << strands.points[next + j].x << ", "
             << strands.points[next + j].y << ", " << strands.points[next + j].z << ") times --scale " << options.scale
             << " is past the range of a float";
        throw ImportError(what.str());
      }
      points.push_back(toSceneAxes(scaled, options.up, front));
    }
    next += n;
    if (n < 2) {
      ++report.tooShort;
      continue;
    }
    const float distance = head.signedDistance(points.front());
    if (!(std::abs(distance) <= options.maxRootDistance)) {
      report.farRoots.push_back({s, distance});
      continue;
    }
    if (std::abs(distance) > options.rootTolerance) {
      // Onto the surface along the distance gradient (twice: the field is only nearly linear).
      glm::vec3 root = points.front();
      for (int i = 0; i < 2; ++i) root -= head.signedDistance(root) * head.gradient(root);
      report.largestSnap = std::max(report.largestSnap, glm::length(root - points.front()));
      points.front() = root;
      ++report.snapped;
    }
    if (points.size() > gpu::kMaxControlPoints) {
      points = resample(points, gpu::kMaxControlPoints);
      ++report.resampled;
    }
    kept.push_back(std::move(points));
  }
  if (kept.empty())
    throw ImportError("no strand to import: " + std::to_string(report.tooShort) + " have fewer than 2 points, " +
                      std::to_string(report.farRoots.size()) + " have roots more than " +
                      std::to_string(options.maxRootDistance) + " scene units from the head");

  // Clusters by root proximity: a strand joins the nearest cluster whose first root lies within the
  // radius (found through a grid of radius-sized cells), else starts one.
  std::vector<std::vector<std::size_t>> clusters;
  std::vector<glm::vec3> seeds;
  std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> grid;
  const auto cellOf = [&](glm::vec3 p) {
    // Clamped so that a point absurdly far away still has a cell (it clusters with nothing).
    const glm::vec3 c = glm::clamp(glm::floor(p / options.clusterRadius), glm::vec3(-1e15f), glm::vec3(1e15f));
    return CellKey{static_cast<std::int64_t>(c.x), static_cast<std::int64_t>(c.y), static_cast<std::int64_t>(c.z)};
  };
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const glm::vec3 root = kept[i].front();
    const CellKey cell = cellOf(root);
    std::size_t best = clusters.size();
    float bestDistance = options.clusterRadius;
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = grid.find({cell.x + dx, cell.y + dy, cell.z + dz});
          if (it == grid.end()) continue;
          for (const std::size_t c : it->second) {
            const float d = glm::length(seeds[c] - root);
            if (d <= bestDistance && clusters[c].size() < kMaxStrandsPerWisp) {
              best = c;
              bestDistance = d;
            }
          }
        }
    if (best == clusters.size()) {
      clusters.emplace_back();
      seeds.push_back(root);
      grid[cell].push_back(best);
    }
    clusters[best].push_back(i);
  }

  std::vector<WispDesc> wisps;
  wisps.reserve(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    const std::vector<std::size_t>& members = clusters[c];
    glm::dvec3 mean(0.0);
    for (const std::size_t i : members) mean += glm::dvec3(kept[i].front());
    mean /= static_cast<double>(members.size());
    // The skeleton: rooted nearest the mean root (ties: the earlier strand in the file).
    std::size_t skeleton = members.front();
    double bestDistance = glm::length(glm::dvec3(kept[skeleton].front()) - mean);
    for (const std::size_t i : members) {
      const double d = glm::length(glm::dvec3(kept[i].front()) - mean);
      if (d < bestDistance) {
        skeleton = i;
        bestDistance = d;
      }
    }
    WispDesc w;
    for (const glm::vec3& p : kept[skeleton]) w.controlPoints.push_back(CapturedPoint{p, 0.0f, 0.0f});
    w.imitators.emplace();
    for (const std::size_t i : members)
      if (i != skeleton) w.imitators->push_back(kept[i]);
    w.strandCount = static_cast<std::uint32_t>(members.size());
    w.thicknessRoot = options.thicknessRoot;
    w.thicknessTip = options.thicknessTip;
    w.thicknessJitter = 0.0f;
    w.seed = static_cast<std::uint32_t>(c + 1);
    report.largestWisp = std::max(report.largestWisp, members.size());
    wisps.push_back(std::move(w));
  }
  report.strandsImported = kept.size();
  report.wisps = wisps.size();
  return wisps;
}

} // namespace hs::compute
