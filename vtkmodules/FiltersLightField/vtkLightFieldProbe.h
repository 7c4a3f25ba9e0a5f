/**
 * @class   vtkLightFieldProbe
 * @brief   the radiance arriving at a point from every direction of the field
 *
 * Input port 0: a vtkLightFieldDataObject. The radiance arriving at Point
 * along each direction of the field's set comes from vlf::FieldGather (the
 * nearest static surface upstream on the subfield rays around the point).
 *
 * Output port 0: the direction set as a closed triangulated sphere of radius
 * Radius around Point: one point per direction d, placed at Point + Radius d
 * and carrying the radiance that arrives from d (travelling along -d) in the
 * point array `incoming_radiance`, with `direction_id` the index of that
 * travel direction -d. The triangles join neighbouring directions ring by
 * ring, so colours interpolate between them.
 *
 * Output port 1: the same as a latitude-longitude image of 2 ImageHeight x
 * ImageHeight pixels, as seen from the point (an environment map), each pixel
 * taking the direction whose HEALPix cell holds its line of sight: up is +y;
 * the centre column looks along +z and the view turns right (towards -x) to
 * the right. Looking along s = (-cos(lat) sin(lon), sin(lat), cos(lat)
 * cos(lon)), with the image's x in degrees of longitude lon from -180 to 180
 * and its y in degrees of latitude lat from -90 to 90. Point arrays
 * `incoming_radiance` (the active scalars) and `direction_id`.
 */
#ifndef vtkLightFieldProbe_h
#define vtkLightFieldProbe_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkLightFieldAlgorithm.h"
#include "vtkImageData.h" // for the output getters
#include "vtkPolyData.h" // for the output getters

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldProbe : public vtkLightFieldAlgorithm
{
public:
  static vtkLightFieldProbe* New();
  vtkTypeMacro(vtkLightFieldProbe, vtkLightFieldAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Where to gather, in scene coordinates (default: the origin).
   */
  vtkSetVector3Macro(Point, double);
  vtkGetVector3Macro(Point, double);
  ///@}

  ///@{
  /**
   * Radius of the sphere on output port 0 (default 1).
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * Rows of the latitude-longitude image on output port 1; it has twice as
   * many columns (default 64).
   */
  vtkSetClampMacro(ImageHeight, int, 1, 8192);
  vtkGetMacro(ImageHeight, int);
  ///@}

  vtkPolyData* GetSphereOutput() { return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0)); }
  vtkImageData* GetImageOutput() { return vtkImageData::SafeDownCast(this->GetOutputDataObject(1)); }

protected:
  vtkLightFieldProbe();
  ~vtkLightFieldProbe() override = default;

  double Point[3] = { 0.0, 0.0, 0.0 };
  double Radius = 1.0;
  int ImageHeight = 64;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
};

#endif
