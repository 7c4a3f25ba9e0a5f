// The diagnostic pictures as a reader sees them, checked in their pixels
// (drawn through EGL, with no X server): the picture chart's image in the
// tone map's colours where its axes say, its colour bar following that map,
// its title drawn; the energy chart's legend beside its curves, not on them.
#include "vtkLightFieldEnergyChart.h"
#include "vtkLightFieldOffscreenWindow.h"
#include "vtkLightFieldPictureChart.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkColorLegend.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "io/image.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

namespace
{

using Rgb = std::array<int, 3>;

// The chart drawn on white in a window of width x height, read back.
struct Drawn
{
  Drawn(vtkContextItem* chart, int width, int height)
    : view(vtkSmartPointer<vtkContextView>::Take(vtkLightFieldOffscreenWindow::NewChartView(chart, width, height)))
    , image(vtkSmartPointer<vtkImageData>::Take(vtkLightFieldOffscreenWindow::NewPixels(view->GetRenderWindow())))
  {
  }

  Rgb at(int x, int y) const
  {
    auto* colours = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    const vtkIdType i = vtkIdType(y) * image->GetDimensions()[0] + x;
    return { colours->GetValue(3 * i), colours->GetValue(3 * i + 1), colours->GetValue(3 * i + 2) };
  }

  // Pixels in [x0, x1) x [y0, y1) that are not the white background.
  int inked(int x0, int y0, int x1, int y1) const
  {
    int count = 0;
    for (int y = std::max(y0, 0); y < std::min(y1, image->GetDimensions()[1]); ++y)
      for (int x = std::max(x0, 0); x < std::min(x1, image->GetDimensions()[0]); ++x)
      {
        const Rgb c = at(x, y);
        count += c[0] + c[1] + c[2] < 3 * 200;
      }
    return count;
  }

  vtkSmartPointer<vtkContextView> view;
  vtkSmartPointer<vtkImageData> image;
};

// 16 x 8 pixels over x in [-8, 8] and y in [0, 4] (spacing 1 and 0.5): grey
// radiance rising to the right past the white point, its top row red.
vtkSmartPointer<vtkImageData> testImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(16, 8, 1);
  image->SetOrigin(-7.5, 0.25, 0.0);
  image->SetSpacing(1.0, 0.5, 1.0);
  vtkNew<vtkDoubleArray> radiance;
  radiance->SetName("radiance");
  radiance->SetNumberOfComponents(3);
  radiance->SetNumberOfTuples(16 * 8);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 16; ++i)
    {
      const double grey = 1.2 * i / 15.0;
      const double pixel[3] = { j == 7 ? 0.8 : grey, j == 7 ? 0.05 : grey, j == 7 ? 0.05 : grey };
      radiance->SetTuple(j * 16 + i, pixel);
    }
  image->GetPointData()->AddArray(radiance);
  return image;
}

// The layout the tests draw: the image's 16 x 8 pixels at 20 screen pixels each.
constexpr int plotX = 90, plotY = 70, scale = 20, windowWidth = 90 + 16 * scale + 190,
              windowHeight = 70 + 8 * scale + 70;

class Pictures : public ::testing::Test
{
protected:
  void SetUp() override
  {
    unsetenv("DISPLAY");
    chart->SetPicture(image, "radiance", exposure);
    chart->SetTitle("A test picture");
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("x (units)");
    chart->GetAxis(vtkAxis::LEFT)->SetTitle("y (units)");
    chart->SetPlotRectangle(plotX, plotY, 16 * scale, 8 * scale);
  }

  const double exposure = 0.5;
  vtkSmartPointer<vtkImageData> image = testImage();
  vtkNew<vtkLightFieldPictureChart> chart;
};

} // namespace

TEST_F(Pictures, TheImageIsDrawnInTheToneMapsColoursWhereItsAxesSay)
{
  const Drawn drawn(chart, windowWidth, windowHeight);
  // The axes span the image's cells exactly.
  EXPECT_DOUBLE_EQ(chart->GetAxis(vtkAxis::BOTTOM)->GetMinimum(), -8.0);
  EXPECT_DOUBLE_EQ(chart->GetAxis(vtkAxis::BOTTOM)->GetMaximum(), 8.0);
  EXPECT_DOUBLE_EQ(chart->GetAxis(vtkAxis::LEFT)->GetMinimum(), 0.0);
  EXPECT_DOUBLE_EQ(chart->GetAxis(vtkAxis::LEFT)->GetMaximum(), 4.0);
  vtkDataArray* radiance = image->GetPointData()->GetArray("radiance");
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 16; ++i)
    {
      const Rgb shown = drawn.at(plotX + i * scale + scale / 2, plotY + j * scale + scale / 2);
      for (int c = 0; c < 3; ++c)
      {
        const int expected = vlf::toSrgb8(float(radiance->GetComponent(j * 16 + i, c)), exposure);
        EXPECT_NEAR(shown[c], expected, 1) << "pixel " << i << "," << j << " channel " << c;
      }
    }
}

TEST_F(Pictures, TheColourBarFollowsTheToneMapUpToTheWhitePoint)
{
  const Drawn drawn(chart, windowWidth, windowHeight);
  EXPECT_DOUBLE_EQ(chart->GetWhitePoint(), std::exp2(-exposure));
  const vtkRectf bar = chart->GetColorBar()->GetPosition();
  // Beside the image, not on it, and inside the window.
  EXPECT_GE(bar.GetX(), plotX + 16 * scale);
  EXPECT_LE(bar.GetX() + bar.GetWidth(), windowWidth);
  EXPECT_GT(bar.GetHeight(), 0.9 * 8 * scale);
  const int x = int(bar.GetX() + 0.5 * bar.GetWidth());
  int checked = 0;
  for (int y = int(bar.GetY()) + 2; y < int(bar.GetY() + bar.GetHeight()) - 2; ++y)
  {
    // The radiance of this row, and the map's colours within a row of it.
    const double t = (y + 0.5 - bar.GetY()) / bar.GetHeight(), row = 1.0 / bar.GetHeight();
    const double white = chart->GetWhitePoint();
    const int low = vlf::toSrgb8(float(std::max(0.0, t - 2 * row) * white), exposure);
    const int high = vlf::toSrgb8(float(std::min(1.0, t + 2 * row) * white), exposure);
    const Rgb shown = drawn.at(x, y);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_GE(shown[c], low - 1) << "row " << y << " (t " << t << ")";
      EXPECT_LE(shown[c], high + 1) << "row " << y << " (t " << t << ")";
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
  // Its axis reads radiance from 0 to the white point, under its units.
  EXPECT_NE(chart->GetColorBarTitle().find("W sr^-1 m^-2"), std::string::npos);
  // Labels and title to its right.
  EXPECT_GT(drawn.inked(int(bar.GetX() + bar.GetWidth()) + 2, int(bar.GetY()), windowWidth,
              int(bar.GetY() + bar.GetHeight())),
    100);
}

TEST_F(Pictures, TheTitleAndTheAxesLabelsAreDrawn)
{
  const int top = plotY + 8 * scale + 2;
  int titled, labelled;
  {
    const Drawn drawn(chart, windowWidth, windowHeight);
    titled = drawn.inked(plotX, top, plotX + 16 * scale, windowHeight);
    labelled = drawn.inked(0, 0, plotX - 2, windowHeight) + drawn.inked(plotX, 0, plotX + 16 * scale, plotY - 2);
  }
  chart->SetTitle("");
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("");
  chart->GetAxis(vtkAxis::BOTTOM)->SetLabelsVisible(false);
  chart->GetAxis(vtkAxis::LEFT)->SetLabelsVisible(false);
  const Drawn bare(chart, windowWidth, windowHeight);
  const int untitled = bare.inked(plotX, top, plotX + 16 * scale, windowHeight);
  const int unlabelled = bare.inked(0, 0, plotX - 2, windowHeight) + bare.inked(plotX, 0, plotX + 16 * scale, plotY - 2);
  std::cout << "ink above the image: " << titled << " with the title, " << untitled << " without; beside and below: "
            << labelled << " with labels, " << unlabelled << " without\n";
  EXPECT_GT(titled, 100);
  EXPECT_LT(untitled, 10);
  EXPECT_GT(labelled, unlabelled + 300);
}

namespace
{

// A propagation's ledger over 12 iterations, its curves spread across the
// log axis, the escaped power levelling where the legend would sit inline.
vtkSmartPointer<vtkTable> energyTable()
{
  auto table = vtkSmartPointer<vtkTable>::New();
  const char* names[] = { "iteration", "emitted", "absorbed", "escaped", "unshot", "residual" };
  for (const char* name : names)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    table->AddColumn(column);
  }
  table->SetNumberOfRows(12);
  for (int k = 0; k < 12; ++k)
  {
    const double unshot = 100.0 * std::pow(0.4, k);
    table->SetValue(k, 0, k);
    table->SetValue(k, 1, 100.0);
    table->SetValue(k, 2, 90.0 - 0.9 * unshot);
    table->SetValue(k, 3, 10.0 - 0.1 * unshot + 1e-3);
    table->SetValue(k, 4, unshot);
    table->SetValue(k, 5, unshot / 100.0);
  }
  return table;
}

} // namespace

TEST(EnergyChart, TheLegendSitsBesideThePlotAreaNotOnIt)
{
  unsetenv("DISPLAY");
  vtkNew<vtkLightFieldEnergyChart> chart;
  chart->SetEnergyTable(energyTable());
  const Drawn drawn(chart, 1000, 600);
  const int* low = chart->GetPoint1();
  const int* high = chart->GetPoint2();
  const vtkRectf legend = chart->GetLegend()->GetBoundingRect(drawn.view->GetContext());
  std::cout << "plot area " << low[0] << "," << low[1] << " to " << high[0] << "," << high[1] << "; legend at "
            << legend.GetX() << "," << legend.GetY() << " size " << legend.GetWidth() << "x" << legend.GetHeight()
            << "\n";
  EXPECT_GT(legend.GetWidth(), 50);
  const bool apart = legend.GetX() >= high[0] || legend.GetX() + legend.GetWidth() <= low[0] ||
    legend.GetY() >= high[1] || legend.GetY() + legend.GetHeight() <= low[1];
  EXPECT_TRUE(apart);
  EXPECT_LE(legend.GetX() + legend.GetWidth(), 1000);
  // The curves are drawn in the plot area: the absorbed power (red) and the
  // residual (green) along most of its width.
  auto columnsWith = [&](const Rgb& colour)
  {
    int columns = 0;
    for (int x = low[0]; x < high[0]; ++x)
    {
      bool found = false;
      for (int y = low[1]; y < high[1] && !found; ++y)
      {
        const Rgb c = drawn.at(x, y);
        found = std::abs(c[0] - colour[0]) + std::abs(c[1] - colour[1]) + std::abs(c[2] - colour[2]) < 60;
      }
      columns += found;
    }
    return columns;
  };
  EXPECT_GT(columnsWith({ 200, 60, 50 }), 0.8 * (high[0] - low[0]));
  EXPECT_GT(columnsWith({ 40, 160, 70 }), 0.8 * (high[0] - low[0]));
}
