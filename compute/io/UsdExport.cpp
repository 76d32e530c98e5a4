#include "UsdExport.h"

#include <charconv>
#include <cmath>

#include "AtomicFile.h"

namespace hs::compute {

namespace {

void appendFloat(std::string& out, float v) {
  char buffer[32];
  // Shortest text that reads back as the same float, so nothing is lost on the way to USD.
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

void appendNumber(std::string& out, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

void appendPoints(std::string& out, std::span<const glm::vec3> points) {
  out += '[';
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) out += ", ";
    out += '(';
    appendFloat(out, points[i].x);
    out += ", ";
    appendFloat(out, points[i].y);
    out += ", ";
    appendFloat(out, points[i].z);
    out += ')';
  }
  out += ']';
}

void appendFloats(std::string& out, std::span<const float> values) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ", ";
    appendFloat(out, values[i]);
  }
  out += ']';
}

void appendExtent(std::string& out, std::span<const glm::vec3> points, std::span<const float> widths) {
  glm::vec3 lo(0.0f), hi(0.0f);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float r = widths.empty() ? 0.0f : 0.5f * widths[i];
    lo = i ? glm::min(lo, points[i] - r) : points[i] - r;
    hi = i ? glm::max(hi, points[i] + r) : points[i] + r;
  }
  const glm::vec3 bounds[2] = {lo, hi};
  appendPoints(out, bounds);
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

} // namespace

void writeUsda(std::span<const StrandSet> frames, const std::filesystem::path& path, const UsdExportOptions& options) {
  const std::string name = path.string();
  if (frames.empty()) throw UsdExportError(name + ": no frames to write");
  if (!(options.framesPerSecond > 0.0) || !std::isfinite(options.framesPerSecond))
    throw UsdExportError(name + ": frames per second must be positive and finite");
  const StrandSet& first = frames.front();
  std::size_t total = 0;
  for (std::size_t i = 0; i < first.pointCounts.size(); ++i) {
    if (first.pointCounts[i] < 2)
      throw UsdExportError(name + ": strand " + std::to_string(i) + " has " + std::to_string(first.pointCounts[i]) +
                           " points; a curve needs at least 2");
    total += first.pointCounts[i];
  }
  const bool widths = !first.thickness.empty();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const StrandSet& s = frames[f];
    const std::string where = name + ": frame " + std::to_string(f);
    if (s.pointCounts != first.pointCounts) throw UsdExportError(where + ": the strands differ from frame 0's");
    if (s.points.size() != total) throw UsdExportError(where + ": point counts do not add up to the points given");
    if (widths && s.thickness.size() != total) throw UsdExportError(where + ": one thickness per point expected");
    for (std::size_t i = 0; i < total; ++i) {
      const glm::vec3& p = s.points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
          (widths && !std::isfinite(s.thickness[i])))
        throw UsdExportError(where + ": point " + std::to_string(i) + " is not finite");
    }
  }

  const bool animated = frames.size() > 1;
  std::string out;
  out.reserve(64 * total * frames.size() + 4096);
  out += "#usda 1.0\n(\n";
  out += "    defaultPrim = \"Hair\"\n";
  out += "    doc = " + quoted(options.comment) + "\n";
  out += "    metersPerUnit = ";
  appendNumber(out, options.metersPerUnit);
  out += "\n    upAxis = \"Y\"\n";
  if (animated) {
    out += "    startTimeCode = 0\n    endTimeCode = " + std::to_string(frames.size() - 1) + "\n";
    out += "    timeCodesPerSecond = ";
    appendNumber(out, options.framesPerSecond);
    out += "\n    framesPerSecond = ";
    appendNumber(out, options.framesPerSecond);
    out += "\n";
  }
  out += ")\n\ndef Xform \"Hair\" (\n    kind = \"component\"\n)\n{\n";
  out += "    def BasisCurves \"Strands\"\n    {\n";
  out += "        uniform token type = \"linear\"\n";
  out += "        uniform token wrap = \"nonperiodic\"\n";
  out += "        int[] curveVertexCounts = [";
  for (std::size_t i = 0; i < first.pointCounts.size(); ++i) {
    if (i) out += ", ";
    out += std::to_string(first.pointCounts[i]);
  }
  out += "]\n";

  const auto emit = [&](const char* declaration, auto&& value) {
    out += "        ";
    out += declaration;
    if (!animated) {
      out += " = ";
      value(frames.front());
      out += "\n";
      return;
    }
    out += ".timeSamples = {\n";
    for (std::size_t f = 0; f < frames.size(); ++f) {
      out += "            " + std::to_string(f) + ": ";
      value(frames[f]);
      out += ",\n";
    }
    out += "        }\n";
  };
  emit("point3f[] points", [&](const StrandSet& s) { appendPoints(out, s.points); });
  emit("float3[] extent", [&](const StrandSet& s) { appendExtent(out, s.points, s.thickness); });
  if (widths) {
    // Widths depend on where a point is along its strand, not on time: frame 0's hold for all.
    out += "        float[] widths = ";
    appendFloats(out, first.thickness);
    out += " (\n            interpolation = \"vertex\"\n        )\n";
  }
  out += "    }\n}\n";

  try {
    writeFileAtomically(path, std::as_bytes(std::span<const char>(out.data(), out.size())));
  } catch (const FileWriteError& e) {
    throw UsdExportError(e.what());
  }
}

} // namespace hs::compute
