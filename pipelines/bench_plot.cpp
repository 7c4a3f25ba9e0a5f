#include "bench_plot.h"

#include "chart_png.h"
#include "scene_vtk.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace vlf::cli {

void writeLogLogPlot(const std::vector<PlotSeries>& series, const std::string& title, const std::string& xTitle,
                     const std::string& yTitle, const std::filesystem::path& path) {
  VtkMessages messages;
  vtkNew<vtkChartXY> chart;
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    chart->GetAxis(axis)->SetLogScale(true);
    chart->GetAxis(axis)->SetTitle(axis == vtkAxis::BOTTOM ? xTitle : yTitle);
  }
  // Ranges that hold every point with a margin (the automatic ones clip the
  // extreme points at the frame).
  double lower[2] = {INFINITY, INFINITY}, upper[2] = {0.0, 0.0};
  for (const PlotSeries& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (s.x[i] > 0.0 && s.y[i] > 0.0) {
        lower[0] = std::min(lower[0], s.x[i]), upper[0] = std::max(upper[0], s.x[i]);
        lower[1] = std::min(lower[1], s.y[i]), upper[1] = std::max(upper[1], s.y[i]);
      }
  if (upper[0] > 0.0) {
    // Room above the points for the legend in the top right corner: a line
    // per series, each about a thirtieth of the plot's height.
    const double legend = std::min(0.5, 0.05 + series.size() / 30.0);
    const double span = std::log10(upper[1] * 1.5) - std::log10(lower[1] / 1.5);
    const double headroom[2] = {1.5, 1.5 * std::pow(10.0, span * legend / (1.0 - legend))};
    for (int k = 0; k < 2; ++k) {
      vtkAxis* axis = chart->GetAxis(k == 0 ? vtkAxis::BOTTOM : vtkAxis::LEFT);
      axis->SetBehavior(vtkAxis::FIXED);
      axis->SetUnscaledRange(lower[k] / 1.5, upper[k] * headroom[k]);
    }
  }
  for (const PlotSeries& s : series) {
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName((s.name + " x").c_str());
    y->SetName(s.name.c_str());
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (s.x[i] > 0.0 && s.y[i] > 0.0) {
        x->InsertNextValue(s.x[i]);
        y->InsertNextValue(s.y[i]);
      }
    if (x->GetNumberOfTuples() == 0) continue;
    table->AddColumn(x);
    table->AddColumn(y);
    // VTK refuses a line through one point (a study of one size): its marker alone.
    vtkPlot* plot = chart->AddPlot(s.line && x->GetNumberOfTuples() > 1 ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    plot->SetColor(s.red, s.green, s.blue, 255);
    plot->SetWidth(2.0);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot)) {
      points->SetMarkerStyle(s.line ? vtkPlotPoints::CIRCLE : vtkPlotPoints::DIAMOND);
      points->SetMarkerSize(s.line ? 6.0f : 12.0f);
    }
  }
  writeChartPng(chart, 900, 640, path, messages);
}

} // namespace vlf::cli
