#pragma once
// The bench's picture: error against time on log-log axes, drawn with VTK's
// charts off screen (writeChartPng).
#include <filesystem>
#include <string>
#include <vector>

namespace vlf::cli {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  bool line = true; // a polyline; otherwise points only
  unsigned char red = 0, green = 0, blue = 0;
};

// One chart, both axes logarithmic; non-positive values are left out.
// InputError naming the file when it cannot be drawn or written.
void writeLogLogPlot(const std::vector<PlotSeries>& series, const std::string& title, const std::string& xTitle,
                     const std::string& yTitle, const std::filesystem::path& path);

} // namespace vlf::cli
