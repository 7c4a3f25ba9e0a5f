#include "vtkLightFieldPictureChart.h"

#include "vtkAxis.h"
#include "vtkColorLegend.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkLightFieldToneMap.h"
#include "vtkObjectFactory.h"
#include "vtkPlotHistogram2D.h"
#include "vtkPointData.h"
#include "vtkTextProperty.h"

#include <cmath>

vtkStandardNewMacro(vtkLightFieldPictureChart);

namespace
{
// The histogram plot of vtkChartHistogram2D, drawing an 8-bit RGB image's
// colours as they are rather than through a transfer function.
class PicturePlot : public vtkPlotHistogram2D
{
public:
  static PicturePlot* New();
  vtkTypeMacro(PicturePlot, vtkPlotHistogram2D);

  void Update() override { this->Output = this->Input; }

  // The cells around the pixel centres, not the centres' span plus one
  // spacing (which is where vtkPlotHistogram2D puts them).
  void GetBounds(double bounds[4]) override
  {
    this->Superclass::GetBounds(bounds);
    if (this->Input)
    {
      const double* spacing = this->Input->GetSpacing();
      for (int axis = 0; axis < 2; ++axis)
      {
        bounds[2 * axis] -= 0.5 * spacing[axis];
        bounds[2 * axis + 1] -= 0.5 * spacing[axis];
      }
    }
  }

protected:
  PicturePlot() = default;
  ~PicturePlot() override = default;
};
vtkStandardNewMacro(PicturePlot);

// Samples of the colour bar's map: enough that linear interpolation between
// them stays within one 8-bit level of the tone map but next to black.
constexpr int colorBarSamples = 256;
} // namespace

vtkLightFieldPictureChart::vtkLightFieldPictureChart()
{
  this->RemovePlotInstance(this->Histogram);
  this->Histogram = vtkSmartPointer<PicturePlot>::New();
  this->AddPlot(this->Histogram);
  this->SetTransferFunction(this->ColorBarMap);
  this->SetShowLegend(true);
  this->ToneMap->SetOutputArrayName("srgb");
  for (int axis : { vtkAxis::BOTTOM, vtkAxis::LEFT })
  {
    this->GetAxis(axis)->SetBehavior(vtkAxis::FIXED);
  }
  this->GetTitleProperties()->SetFontSize(15);
  this->SetColorBarTitle("radiance per channel (W sr^-1 m^-2)");
  this->BuildColorBar(0.0);
}

vtkLightFieldPictureChart::~vtkLightFieldPictureChart() = default;

void vtkLightFieldPictureChart::SetPicture(vtkImageData* image, const char* array, double exposure)
{
  this->ToneMap->SetInputData(image);
  this->ToneMap->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  this->ToneMap->SetExposure(exposure);
  this->ToneMap->Update();
  auto* mapped = vtkImageData::SafeDownCast(this->ToneMap->GetOutputDataObject(0));
  vtkDataArray* colours = mapped ? mapped->GetPointData()->GetArray("srgb") : nullptr;
  if (!colours)
  {
    vtkErrorMacro("the picture has no radiance array '" << (array ? array : "") << "' to show");
    return;
  }
  this->Picture = vtkSmartPointer<vtkImageData>::New();
  this->Picture->CopyStructure(image);
  this->Picture->GetPointData()->SetScalars(colours);
  this->Histogram->SetInputData(this->Picture);
  this->Histogram->Update();
  double bounds[4];
  this->Histogram->GetBounds(bounds);
  this->GetAxis(vtkAxis::BOTTOM)->SetRange(bounds[0], bounds[1]);
  this->GetAxis(vtkAxis::LEFT)->SetRange(bounds[2], bounds[3]);
  this->BuildColorBar(exposure);
  this->Modified();
}

vtkImageData* vtkLightFieldPictureChart::GetPicture()
{
  return this->Picture;
}

vtkColorLegend* vtkLightFieldPictureChart::GetColorBar()
{
  return vtkColorLegend::SafeDownCast(this->Legend);
}

void vtkLightFieldPictureChart::SetColorBarTitle(const std::string& title)
{
  this->GetColorBar()->SetTitle(title);
}

std::string vtkLightFieldPictureChart::GetColorBarTitle()
{
  return this->GetColorBar()->GetTitle();
}

void vtkLightFieldPictureChart::SetPlotRectangle(float x, float y, float width, float height)
{
  this->SetLayoutStrategy(vtkChart::AXES_TO_RECT);
  this->SetSize(vtkRectf(x, y, width, height));
}

void vtkLightFieldPictureChart::BuildColorBar(double exposure)
{
  // The same tone map as the picture's, over a ramp of grey radiance.
  this->WhitePoint = std::exp2(-exposure);
  vtkNew<vtkDoubleArray> ramp;
  ramp->SetName("radiance");
  ramp->SetNumberOfTuples(colorBarSamples);
  for (int k = 0; k < colorBarSamples; ++k)
  {
    ramp->SetValue(k, this->WhitePoint * k / (colorBarSamples - 1));
  }
  vtkNew<vtkImageData> samples;
  samples->SetDimensions(colorBarSamples, 1, 1);
  samples->GetPointData()->SetScalars(ramp);
  vtkNew<vtkLightFieldToneMap> toneMap;
  toneMap->SetInputData(samples);
  toneMap->SetExposure(exposure);
  toneMap->Update();
  vtkDataArray* colours = vtkImageData::SafeDownCast(toneMap->GetOutput())->GetPointData()->GetScalars();
  this->ColorBarMap->RemoveAllPoints();
  for (int k = 0; k < colorBarSamples; ++k)
  {
    this->ColorBarMap->AddRGBPoint(ramp->GetValue(k), colours->GetComponent(k, 0) / 255.0,
      colours->GetComponent(k, 1) / 255.0, colours->GetComponent(k, 2) / 255.0);
  }
}

void vtkLightFieldPictureChart::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Picture: " << (this->Picture ? "set" : "none") << "\n";
  os << indent << "WhitePoint: " << this->WhitePoint << "\n";
  os << indent << "ColorBarTitle: " << this->GetColorBarTitle() << "\n";
}
