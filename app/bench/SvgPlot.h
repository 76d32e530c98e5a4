// A line chart as a standalone SVG document (no dependency): log-scaled axes with decade ticks,
// one polyline with markers per series, a legend. Used by `hairsketch bench --plot`.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hs::app {

struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points; // (x, y), both > 0
};

struct PlotText {
  std::string title;
  std::string subtitle; // e.g. the device and driver
  std::string xLabel;
  std::string yLabel;
};

// Points with x or y <= 0 are left out; series with no point are left out of the legend.
std::string svgLogLogPlot(const PlotText& text, const std::vector<PlotSeries>& series);

} // namespace hs::app
