/**
 * @class   vtkLightFieldDynamicObject
 * @brief   a movable object placed in a built light field: its light, its shadow and bounce on the scene
 *
 * Input port 0: a vtkLightFieldDataObject (vtkLightFieldBuilder or
 * vtkLightFieldReader port 1). Input port 1: the object, a vtkPolyData of
 * triangles in its own frame, with an optional 3-component cell array
 * `reflectance` (DefaultReflectance otherwise) and an optional `emission`,
 * which only SHADING_FIELD with SHADOWS_FIELD carries (an error otherwise).
 *
 * The placement is Scale, then Rotation (degrees about x, then y, then z),
 * then Translation, as the core's vlf::ObjectTransform; or, when a Transform
 * is set, that transform decomposed into the same (its scale averaged over
 * the axes, since the object scales uniformly). GetMTime folds in the
 * Transform's, so moving the object re-executes this filter and nothing
 * upstream.
 *
 * Outputs:
 *  - port 0: the object mesh in world space, each triangle cut into
 *    Subdivisions^2 for display, with point and cell arrays `irradiance` and
 *    `radiance` (3 components, the front side).
 *  - port 1: the static element mesh (as the builder's port 0) with
 *    `radiance_front` / `radiance_back` including the object's shadow and
 *    bounce as ShadowMode casts them (every bounce with SHADOWS_FIELD), and
 *    `irradiance_front` with the irradiance change; the changes
 *    `radiance_change_front` / `radiance_change_back`, and the point array
 *    `radiance` (area-weighted mean of the front radiance around each
 *    corner). Field data:
 *    `evaluated_sides`, `skipped_sides` (element sides out of the object's
 *    reach, left unchanged), `shading_ms`, `shadow_ms`.
 *  - port 2: a vtkTable of one row: the object's energy (objectEnergy,
 *    channel sums) and the work counts. With a field mode (SHADING_FIELD or
 *    SHADOWS_FIELD), also the coupled ledger of the field with the object in
 *    it (vlf::CoupledLedger, channel sums): `emitted`, `absorbed_by_scene`,
 *    `absorbed_by_object`, `escaped`, `unshot`, `quadrature`, `intercepted_by_object`,
 *    `imbalance` (the ledger's own, max over channels), and the solve:
 *    `cut_rays`, `iterations`, `residual`, `cut_ms`, `direct_ms`, `solve_ms`.
 *
 * The object is placed by vlf::placeObjectInField, in any combination of
 * modes: its light and its changes to the scene come out together. Only what
 * a change needs is recomputed: the field-side caches (Embree scene, gathers,
 * the field coupling, the base element mesh) are kept while the input field
 * is the same; the placement is kept until the object moves, the object
 * itself or a mode changes (Subdivisions, for one, only redraws).
 */
#ifndef vtkLightFieldDynamicObject_h
#define vtkLightFieldDynamicObject_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkLightFieldAlgorithm.h"
#include "vtkPolyData.h" // for the output getters
#include "vtkTable.h" // for the output getters

#include <memory>

class vtkLightFieldDataObject;
class vtkLinearTransform;

class VLFFILTERSLIGHTFIELD_EXPORT vtkLightFieldDynamicObject : public vtkLightFieldAlgorithm
{
public:
  static vtkLightFieldDynamicObject* New();
  vtkTypeMacro(vtkLightFieldDynamicObject, vtkLightFieldAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The light the object receives and what it does to the scene; by
   * default the core's (vlf::ObjectShadingSettings, ObjectShadowSettings:
   * SHADING_FIELD and SHADOWS_FIELD, the object in the field's own
   * transport).
   */
  /// The values of vlf::ObjectShadingMode.
  enum ShadingModes
  {
    SHADING_SIMPLE = 0,
    SHADING_ADVANCED = 1,
    SHADING_FULL = 2,
    SHADING_FIELD = 3
  };
  /// The values of vlf::ObjectShadowMode.
  enum ShadowModes
  {
    SHADOWS_NONE = 0,
    SHADOWS_HARD = 1,
    SHADOWS_SOFT = 2,
    SHADOWS_FULL = 3,
    SHADOWS_FIELD = 4
  };
  vtkSetClampMacro(ShadingMode, int, SHADING_SIMPLE, SHADING_FIELD);
  vtkGetMacro(ShadingMode, int);
  const char* GetShadingModeAsString() const;
  vtkSetClampMacro(ShadowMode, int, SHADOWS_NONE, SHADOWS_FIELD);
  vtkGetMacro(ShadowMode, int);
  const char* GetShadowModeAsString() const;
  ///@}

  ///@{
  /**
   * Placement without a Transform: uniform scale (> 0), rotation in degrees
   * about x, then y, then z, translation.
   */
  vtkSetMacro(Scale, double);
  vtkGetMacro(Scale, double);
  vtkSetVector3Macro(Rotation, double);
  vtkGetVector3Macro(Rotation, double);
  vtkSetVector3Macro(Translation, double);
  vtkGetVector3Macro(Translation, double);
  ///@}

  ///@{
  /**
   * A transform that replaces Scale, Rotation and Translation when set (such
   * as a vtkBoxWidget2's). Its changes re-execute this filter.
   */
  virtual void SetTransform(vtkLinearTransform* transform);
  vtkGetObjectMacro(Transform, vtkLinearTransform);
  ///@}

  ///@{
  /**
   * With UseColor, Color replaces the reflectance of the whole object.
   * DefaultReflectance is used for an object without a `reflectance` array.
   */
  vtkSetMacro(UseColor, bool);
  vtkGetMacro(UseColor, bool);
  vtkBooleanMacro(UseColor, bool);
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  vtkSetVector3Macro(DefaultReflectance, double);
  vtkGetVector3Macro(DefaultReflectance, double);
  ///@}

  ///@{
  /**
   * Spacing of the shading samples as a fraction of the object's bounding
   * radius (default 0.25); display subdivision of each triangle (default 2).
   */
  vtkSetClampMacro(SampleSpacing, double, 1e-3, 10.0);
  vtkGetMacro(SampleSpacing, double);
  vtkSetClampMacro(Subdivisions, int, 1, 32);
  vtkGetMacro(Subdivisions, int);
  ///@}

  /**
   * Connects the object polydata to input port 1.
   */
  void SetObjectConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetObjectData(vtkPolyData* object);

  vtkPolyData* GetObjectMesh() { return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0)); }
  vtkPolyData* GetElementMesh() { return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1)); }
  vtkTable* GetEnergy() { return vtkTable::SafeDownCast(this->GetOutputDataObject(2)); }

  ///@{
  /**
   * What the last execution did, in milliseconds: placing the object (its
   * light and its changes to the scene, which vlf::placeObjectInField works
   * out together; 0 when the placement was reused), putting the changes on
   * the element mesh, and the whole update; the element sides evaluated and
   * skipped.
   */
  double GetLastShadingTime() const { return this->Last.shadingMs; }
  double GetLastShadowTime() const { return this->Last.shadowMs; }
  double GetLastUpdateTime() const { return this->Last.updateMs; }
  vtkIdType GetLastEvaluatedSides() const { return this->Last.evaluatedSides; }
  vtkIdType GetLastSkippedSides() const { return this->Last.skippedSides; }
  ///@}

  /**
   * How many times this filter has placed the object (worked out its light
   * and its changes to the scene): an execution that reuses the placement
   * leaves it as it was.
   */
  vtkIdType GetPlacementCount() const { return this->PlacementCount; }

  ///@{
  /**
   * With a field mode, the split of the placement's time (the links the
   * object cuts, the direct light, the coupled solve; 0 when reused or
   * without a field mode) and the solve's iterations (-1 without a field
   * mode).
   */
  double GetLastCutTime() const { return this->Last.cutMs; }
  double GetLastDirectTime() const { return this->Last.directMs; }
  double GetLastSolveTime() const { return this->Last.solveMs; }
  int GetLastIterations() const { return this->Last.iterations; }
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkLightFieldDynamicObject();
  ~vtkLightFieldDynamicObject() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  std::string PropertyOf(const std::string& parameter) const override;

  int ShadingMode = SHADING_FIELD; // the constructor reads the core's defaults
  int ShadowMode = SHADOWS_FIELD;
  double Scale = 1.0;
  double Rotation[3] = { 0.0, 0.0, 0.0 };
  double Translation[3] = { 0.0, 0.0, 0.0 };
  bool UseColor = false;
  double Color[3] = { 0.7, 0.7, 0.7 };
  double DefaultReflectance[3] = { 0.7, 0.7, 0.7 };
  double SampleSpacing = 0.25;
  int Subdivisions = 2;
  vtkLinearTransform* Transform = nullptr;

private:
  // The steps of RequestData, in order; each throws std::exception on bad
  // input, and works on State.
  void UpdateStaticSide(vtkLightFieldDataObject* input);
  void UpdateObject(vtkPolyData* objectIn);
  void PlaceObject();
  void FillObjectOutput(vtkPolyData* output);
  void FillElementOutput(vtkPolyData* output);
  void FillEnergyOutput(vtkTable* output);

  struct Cache;
  std::unique_ptr<Cache> State;
  // What the last execution did (the GetLast* above), from nothing at
  // the start of each.
  struct LastExecution
  {
    double shadingMs = 0.0, shadowMs = 0.0, updateMs = 0.0, cutMs = 0.0, directMs = 0.0, solveMs = 0.0;
    int iterations = -1;
    vtkIdType evaluatedSides = 0, skippedSides = 0;
  };
  LastExecution Last;
  vtkIdType PlacementCount = 0;
};

#endif
