/**
 * @class   vtkLightFieldProducer
 * @brief   superclass of the algorithms that make the light field of a scene:
 *          vtkLightFieldBuilder builds it, vtkLightFieldReader reads it
 *
 * Input port 0: the scene, a vtkPolyData of triangles with the cell arrays
 * `reflectance` and `emission` (see vtkVLFSceneConversion.h; vtkVLFSceneReader
 * produces it). Output port 0: the surface elements as a vtkPolyData coloured
 * by the solution (arrays `radiance_front`, `radiance_back`,
 * `irradiance_front`, `element_id`, `triangle_id` per element and `radiance`
 * per point). Output port 1: the field, a vtkLightFieldDataObject, for the
 * diagnostics.
 *
 * RequestData converts the scene (its load warnings with vtkWarningMacro)
 * and puts the field MakeField makes for it, and its element mesh, on the
 * outputs; RequestInformation gives downstream the subfields' resolution
 * (vtkLightFieldDataObject::SUBFIELD_RESOLUTION) when PlannedResolution knows
 * it before the field is made.
 */
#ifndef vtkLightFieldProducer_h
#define vtkLightFieldProducer_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkLightFieldAlgorithm.h"
#include "vtkLightFieldDataObject.h" // for the output getters
#include "vtkPolyData.h" // for the output getters

namespace vlf
{
struct LightField;
struct LoadReport;
struct Scene;
}

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldProducer : public vtkLightFieldAlgorithm
{
public:
  vtkTypeMacro(vtkLightFieldProducer, vtkLightFieldAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkPolyData* GetElementMesh() { return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0)); }
  vtkLightFieldDataObject* GetField() { return vtkLightFieldDataObject::SafeDownCast(this->GetOutputDataObject(1)); }

protected:
  vtkLightFieldProducer();
  ~vtkLightFieldProducer() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * The scene on input port 0 (`input`, null when nothing is connected to an
   * optional port), its load warnings in `report`; throws std::exception,
   * which RequestData reports. The default converts `input`.
   */
  virtual vlf::Scene InputScene(vtkPolyData* input, vlf::LoadReport* report);

  /**
   * The field of `scene`; throws std::exception, which RequestData reports.
   */
  virtual vlf::LightField MakeField(const vlf::Scene& scene) = 0;

  /**
   * The subfields' resolution the field will have, or 0 when it is not known
   * before the field is made.
   */
  virtual int PlannedResolution() = 0;
};

#endif
