/**
 * @class   vtkVLFSceneReader
 * @brief   reads a vlf scene: OBJ with its MTL, or VTK XML PolyData
 *
 * Output: the scene's triangles as a vtkPolyData with the cell arrays
 * `reflectance` and `emission` (3 components, double) and the materials
 * (see vtkVLFSceneConversion.h), ready for vtkLightFieldBuilder. A .vtp file
 * must carry those cell arrays itself; polygons are fan-triangulated.
 * A bad file is an error naming the file and the problem.
 */
#ifndef vtkVLFSceneReader_h
#define vtkVLFSceneReader_h

#include "vlfIOLightFieldModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class VLFIOLIGHTFIELD_EXPORT vtkVLFSceneReader : public vtkPolyDataAlgorithm
{
public:
  static vtkVLFSceneReader* New();
  vtkTypeMacro(vtkVLFSceneReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The scene file: .vtp (any case) or OBJ.
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Whether a scene without an emitter is an error (default: on, as for a
   * static scene; a dynamic object need not emit).
   */
  vtkSetMacro(RequireEmitter, bool);
  vtkGetMacro(RequireEmitter, bool);
  vtkBooleanMacro(RequireEmitter, bool);
  ///@}

protected:
  vtkVLFSceneReader();
  ~vtkVLFSceneReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  bool RequireEmitter = true;
};

#endif
