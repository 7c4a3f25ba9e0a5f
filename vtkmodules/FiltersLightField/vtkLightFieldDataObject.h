/**
 * @class   vtkLightFieldDataObject
 * @brief   a built virtual light field and the scene it belongs to
 *
 * The data object that vtkLightFieldBuilder and vtkLightFieldReader produce
 * and the diagnostics (vtkLightFieldProbe, vtkLightFieldSlice,
 * vtkLightFieldEnergy) consume. It holds the field and its scene by shared
 * pointers to const: a field is never modified once built, so ShallowCopy and
 * DeepCopy both share them, and a pipeline never copies the (large) field.
 */
#ifndef vtkLightFieldDataObject_h
#define vtkLightFieldDataObject_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkDataObject.h"

#include <memory>

namespace vlf
{
struct LightField;
struct Scene;
}

class vtkInformationIntegerKey;

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldDataObject : public vtkDataObject
{
public:
  static vtkLightFieldDataObject* New();
  vtkTypeMacro(vtkLightFieldDataObject, vtkDataObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The field and the scene it was built for (both, or neither).
   */
  VTK_WRAPEXCLUDE void SetField(
    std::shared_ptr<const vlf::LightField> field, std::shared_ptr<const vlf::Scene> scene);
  VTK_WRAPEXCLUDE const std::shared_ptr<const vlf::LightField>& GetField() const { return this->Field; }
  VTK_WRAPEXCLUDE const std::shared_ptr<const vlf::Scene>& GetScene() const { return this->Scene; }

  ///@{
  /**
   * Summaries of the field, for scripts; 0 when empty.
   */
  bool HasField() const { return this->Field != nullptr; }
  vtkIdType GetNumberOfElements() const;
  vtkIdType GetNumberOfDirections() const;
  int GetResolution() const;
  int GetNumberOfIterations() const;
  ///@}

  /**
   * The direction of the field's set nearest to (x, y, z) (the one whose
   * HEALPix cell contains it), or -1 when empty.
   */
  vtkIdType FindDirection(double x, double y, double z) const;

  void Initialize() override;
  void ShallowCopy(vtkDataObject* source) override;
  void DeepCopy(vtkDataObject* source) override;
  unsigned long GetActualMemorySize() override;

  ///@{
  /**
   * The field in a pipeline information object or vector.
   */
  static vtkLightFieldDataObject* GetData(vtkInformation* info);
  static vtkLightFieldDataObject* GetData(vtkInformationVector* vector, int i = 0);
  ///@}

  /**
   * Rays per side of every subfield of the field an output port will hold:
   * set on that port's information in RequestInformation by the algorithms
   * that make fields (vtkLightFieldBuilder, vtkLightFieldReader), before the
   * field exists, so that vtkLightFieldSlice can give its WHOLE_EXTENT then.
   */
  static vtkInformationIntegerKey* SUBFIELD_RESOLUTION();

protected:
  vtkLightFieldDataObject() = default;
  ~vtkLightFieldDataObject() override = default;

private:
  std::shared_ptr<const vlf::LightField> Field;
  std::shared_ptr<const vlf::Scene> Scene;
};

#endif
