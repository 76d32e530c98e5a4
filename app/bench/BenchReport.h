// Output of `hairsketch bench`: the table on the terminal, the same run as JSON and CSV, and the
// SVG of GPU time against strand count per pass. Files are written atomically.
#pragma once

#include <filesystem>
#include <ostream>

#include "Bench.h"

namespace hs::app {

void printBenchTable(std::ostream& out, const BenchRun& run);
void writeBenchJson(const std::filesystem::path& path, const BenchRun& run);
void writeBenchCsv(const std::filesystem::path& path, const BenchRun& run);
// Rows of the strand sweep (and full strands), one series per pass plus the whole frame.
void writeBenchPlot(const std::filesystem::path& path, const BenchRun& run);

} // namespace hs::app
