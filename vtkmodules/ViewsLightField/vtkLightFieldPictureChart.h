/**
 * @class   vtkLightFieldPictureChart
 * @brief   a radiance image for people: the picture on axes, a title and a
 *          colour bar of the tone map with its units
 *
 * SetPicture takes a 2-D vtkImageData with a radiance array (3 components,
 * or 1 for grey) and shows it exactly as vlf writes PNG files
 * (vtkLightFieldToneMap at Exposure), each pixel drawn as the cell around
 * its point: pixel (i, j) spans origin + (i -+ 1/2, j -+ 1/2) spacing in the
 * axes' units, so the bottom and left axes read the image's own coordinates
 * (their titles are the caller's: GetAxis(vtkAxis::BOTTOM)->SetTitle...).
 *
 * The colour bar on the right (a vtkColorLegend) is the same tone map over
 * the radiance of one channel, from 0 to the white point 2^-Exposure where
 * the map clips: a grey pixel of radiance L has the colour of the bar at L,
 * and each channel of a coloured pixel reads on the bar the same way. Its
 * title says the units (ColorBarTitle).
 *
 * With SetPlotRectangle the image fills the given rectangle of the scene
 * exactly (the chart's AXES_TO_RECT layout), so that a pixel of the image is
 * a whole number of screen pixels when the caller chooses the size so.
 */
#ifndef vtkLightFieldPictureChart_h
#define vtkLightFieldPictureChart_h

#include "vlfViewsLightFieldModule.h"
#include "vtkChartHistogram2D.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkColorLegend;
class vtkColorTransferFunction;
class vtkImageData;
class vtkLightFieldToneMap;

class VLFVIEWSLIGHTFIELD_EXPORT vtkLightFieldPictureChart : public vtkChartHistogram2D
{
public:
  static vtkLightFieldPictureChart* New();
  vtkTypeMacro(vtkLightFieldPictureChart, vtkChartHistogram2D);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Shows the point array `array` of `image` (2-D, its origin and spacing
   * the axes' coordinates of its pixel centres), tone-mapped at `exposure`
   * stops, and the colour bar of that tone map. The axes span the image.
   */
  void SetPicture(vtkImageData* image, const char* array, double exposure);

  /**
   * The tone-mapped picture as drawn (8-bit RGB, the image's geometry).
   */
  vtkImageData* GetPicture();

  ///@{
  /**
   * The colour bar: its legend item, and the radiance where it turns white.
   */
  vtkColorLegend* GetColorBar();
  double GetWhitePoint() const { return this->WhitePoint; }
  ///@}

  ///@{
  /**
   * The colour bar's title (default: radiance per channel in the scene
   * emitters' units).
   */
  void SetColorBarTitle(const std::string& title);
  std::string GetColorBarTitle();
  ///@}

  /**
   * Places the image's axes at exactly this rectangle of the scene, in
   * pixels from the lower left corner (the title, the axes' labels and the
   * colour bar go around it).
   */
  void SetPlotRectangle(float x, float y, float width, float height);

protected:
  vtkLightFieldPictureChart();
  ~vtkLightFieldPictureChart() override;

private:
  // The colour bar's map: the tone map sampled from 0 to the white point.
  void BuildColorBar(double exposure);

  vtkNew<vtkLightFieldToneMap> ToneMap;
  vtkNew<vtkColorTransferFunction> ColorBarMap;
  vtkSmartPointer<vtkImageData> Picture;
  double WhitePoint = 1.0;
};

#endif
