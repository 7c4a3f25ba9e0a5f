/**
 * @class   vtkLightFieldSlice
 * @brief   one parallel subfield of the field, seen as an image of its rays
 *
 * Input port 0: a vtkLightFieldDataObject. Output: a vtkImageData of n x n
 * points, one per ray of the subfield that carries the chosen direction d,
 * placed where the ray enters the subfield's window (the plane across the
 * scene's bounding sphere, facing d) with the image axes i, j along the
 * subfield's u, v and the image's third axis along d (a direction matrix),
 * so that the image sits in the scene in world space.
 *
 * Crossings are counted along d, from the window: CrossingIndex k = 0 is the
 * first surface each ray meets, k < 0 counts from the last (-1: the last).
 * Point arrays:
 * - `radiance`: leaving the k-th crossing along d (the active scalars);
 * - `radiance_reverse`: leaving it along -d, towards the window;
 * - `depth`: distance along d from the window to the k-th crossing;
 * - `element`: its element id;
 * - `crossings`: how many surfaces the ray crosses.
 * Rays with fewer crossings than k asks for have radiance 0, depth NaN and
 * element -1. Field data: `direction_id` and `direction` (d).
 */
#ifndef vtkLightFieldSlice_h
#define vtkLightFieldSlice_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkLightFieldAlgorithm.h"
#include "vtkImageData.h" // for the output getters

namespace vlf
{
struct LightField;
struct Scene;
struct Subfield;
}

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldSlice : public vtkLightFieldAlgorithm
{
public:
  static vtkLightFieldSlice* New();
  vtkTypeMacro(vtkLightFieldSlice, vtkLightFieldAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Index of d in the field's direction set; -1 (the default): the direction
   * nearest DirectionNear.
   */
  vtkSetClampMacro(Direction, int, -1, VTK_INT_MAX);
  vtkGetMacro(Direction, int);
  ///@}

  ///@{
  /**
   * Used when Direction is -1: d is the direction of the set whose HEALPix
   * cell holds this vector (default: (0, 0, 1)).
   */
  vtkSetVector3Macro(DirectionNear, double);
  vtkGetVector3Macro(DirectionNear, double);
  ///@}

  ///@{
  /**
   * Which crossing along each ray (default 0, the first; -1 the last).
   */
  vtkSetMacro(CrossingIndex, int);
  vtkGetMacro(CrossingIndex, int);
  ///@}

  vtkImageData* GetOutput() { return vtkImageData::SafeDownCast(this->GetOutputDataObject(0)); }

protected:
  vtkLightFieldSlice();
  ~vtkLightFieldSlice() override = default;

  int Direction = -1;
  double DirectionNear[3] = { 0.0, 0.0, 1.0 };
  int CrossingIndex = 0;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  // The point arrays of the image: at each ray, its CrossingIndex-th crossing.
  void FillCrossings(vtkImageData* image, const vlf::Scene& scene, const vlf::LightField& field,
    const vlf::Subfield& subfield, bool forward);
};

#endif
