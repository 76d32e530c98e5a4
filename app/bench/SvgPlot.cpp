#include "SvgPlot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace hs::app {

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
    case '&': out += "&amp;"; break;
    case '<': out += "&lt;"; break;
    case '>': out += "&gt;"; break;
    case '"': out += "&quot;"; break;
    default: out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1f", v);
  return buffer;
}

std::string tickLabel(double v) {
  char buffer[32];
  if (v >= 1e6) std::snprintf(buffer, sizeof(buffer), "%gM", v / 1e6);
  else if (v >= 1e3) std::snprintf(buffer, sizeof(buffer), "%gk", v / 1e3);
  else std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

// Colour-blind-safe palette (Okabe-Ito), then greys.
const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442",
                          "#999999", "#666666"};

} // namespace

std::string svgLogLogPlot(const PlotText& text, const std::vector<PlotSeries>& series) {
  constexpr double kWidth = 900, kHeight = 560, kLeft = 80, kRight = 220, kTop = 60, kBottom = 60;
  double xMin = std::numeric_limits<double>::max(), xMax = 0, yMin = std::numeric_limits<double>::max(), yMax = 0;
  for (const PlotSeries& s : series)
    for (const auto& [x, y] : s.points) {
      if (x <= 0 || y <= 0) continue;
      xMin = std::min(xMin, x), xMax = std::max(xMax, x), yMin = std::min(yMin, y), yMax = std::max(yMax, y);
    }
  if (xMax <= 0) xMin = 1, xMax = 10, yMin = 1, yMax = 10;
  // Whole decades around the data.
  const double lx0 = std::floor(std::log10(xMin)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(xMax)));
  const double ly0 = std::floor(std::log10(yMin)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(yMax)));
  const double plotW = kWidth - kLeft - kRight, plotH = kHeight - kTop - kBottom;
  auto px = [&](double x) { return kLeft + (std::log10(x) - lx0) / (lx1 - lx0) * plotW; };
  auto py = [&](double y) { return kTop + plotH - (std::log10(y) - ly0) / (ly1 - ly0) * plotH; };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << kLeft << "\" y=\"24\" font-size=\"16\">" << escaped(text.title) << "</text>\n";
  svg << "<text x=\"" << kLeft << "\" y=\"42\" fill=\"#555\">" << escaped(text.subtitle) << "</text>\n";
  for (double d = lx0; d <= lx1; ++d) {
    const double x = px(std::pow(10.0, d));
    svg << "<line x1=\"" << number(x) << "\" y1=\"" << kTop << "\" x2=\"" << number(x) << "\" y2=\"" << kTop + plotH
        << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << number(x) << "\" y=\"" << kTop + plotH + 18 << "\" text-anchor=\"middle\">"
        << tickLabel(std::pow(10.0, d)) << "</text>\n";
  }
  for (double d = ly0; d <= ly1; ++d) {
    const double y = py(std::pow(10.0, d));
    svg << "<line x1=\"" << kLeft << "\" y1=\"" << number(y) << "\" x2=\"" << kLeft + plotW << "\" y2=\"" << number(y)
        << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << kLeft - 8 << "\" y=\"" << number(y + 4) << "\" text-anchor=\"end\">"
        << tickLabel(std::pow(10.0, d)) << "</text>\n";
  }
  svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plotW << "\" height=\"" << plotH
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
  svg << "<text x=\"" << kLeft + plotW / 2 << "\" y=\"" << kHeight - 16 << "\" text-anchor=\"middle\">"
      << escaped(text.xLabel) << "</text>\n";
  svg << "<text transform=\"translate(22," << kTop + plotH / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
      << escaped(text.yLabel) << "</text>\n";

  int legend = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& p : series[i].points)
      if (p.first > 0 && p.second > 0) pts.push_back(p);
    if (pts.empty()) continue;
    std::sort(pts.begin(), pts.end());
    const char* colour = kColours[i % (sizeof(kColours) / sizeof(kColours[0]))];
    const bool dashed = i >= 7;
    svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\"" << (dashed ? " stroke-dasharray=\"6 3\"" : "")
        << " points=\"";
    for (const auto& [x, y] : pts) svg << number(px(x)) << "," << number(py(y)) << " ";
    svg << "\"/>\n";
    for (const auto& [x, y] : pts)
      svg << "<circle cx=\"" << number(px(x)) << "\" cy=\"" << number(py(y)) << "\" r=\"3\" fill=\"" << colour << "\"/>\n";
    const double ly = kTop + 10 + 20.0 * legend++;
    svg << "<line x1=\"" << kLeft + plotW + 16 << "\" y1=\"" << ly << "\" x2=\"" << kLeft + plotW + 40 << "\" y2=\"" << ly
        << "\" stroke=\"" << colour << "\" stroke-width=\"2\"" << (dashed ? " stroke-dasharray=\"6 3\"" : "") << "/>\n";
    svg << "<text x=\"" << kLeft + plotW + 46 << "\" y=\"" << ly + 4 << "\">" << escaped(series[i].name) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

} // namespace hs::app
