/**
 * @class   vtkLightFieldToneMap
 * @brief   radiance to 8-bit sRGB colours, exactly as vlf writes PNG files
 *
 * Adds to a dataset an unsigned char array of 3 components (OutputArrayName,
 * default `srgb`) holding, per tuple of the input array (by default the point
 * array `radiance`; choose another with SetInputArrayToProcess), each
 * channel times 2^Exposure through the sRGB transfer curve (vlf::toSrgb8).
 * A 1-component input is shown as grey. The colours become the active
 * scalars of their points or cells: map them with
 * vtkMapper::SetColorModeToDirectScalars, or write an image of them with
 * vtkPNGWriter.
 */
#ifndef vtkLightFieldToneMap_h
#define vtkLightFieldToneMap_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkPassInputTypeAlgorithm.h"

#include <string>

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldToneMap : public vtkPassInputTypeAlgorithm
{
public:
  static vtkLightFieldToneMap* New();
  vtkTypeMacro(vtkLightFieldToneMap, vtkPassInputTypeAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Exposure in stops (EV): radiance is scaled by 2^Exposure (default 0).
   */
  vtkSetMacro(Exposure, double);
  vtkGetMacro(Exposure, double);
  ///@}

  ///@{
  /**
   * Name of the colour array (default "srgb").
   */
  vtkSetStdStringFromCharMacro(OutputArrayName);
  vtkGetCharFromStdStringMacro(OutputArrayName);
  ///@}

protected:
  vtkLightFieldToneMap();
  ~vtkLightFieldToneMap() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Exposure = 0.0;
  std::string OutputArrayName = "srgb";
};

#endif
