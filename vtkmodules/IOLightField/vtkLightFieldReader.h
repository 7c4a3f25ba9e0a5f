/**
 * @class   vtkLightFieldReader
 * @brief   reads a light field file written by `vlf build`
 *
 * Input port 0: the scene the field was built for (a vtkPolyData as
 * vtkVLFSceneReader makes it): the file keeps only the crossings and the
 * solution, and the element mesh is rebuilt from the scene. Outputs as every
 * vtkLightFieldProducer's: port 0 the element mesh with the radiance arrays,
 * port 1 the vtkLightFieldDataObject. A missing, damaged or foreign file, or
 * one built for another scene, is an error naming the file and the problem.
 */
#ifndef vtkLightFieldReader_h
#define vtkLightFieldReader_h

#include "vlfIOLightFieldModule.h"
#include "vtkLightFieldProducer.h"

#include <string>

class VLFIOLIGHTFIELD_EXPORT vtkLightFieldReader : public vtkLightFieldProducer
{
public:
  static vtkLightFieldReader* New();
  vtkTypeMacro(vtkLightFieldReader, vtkLightFieldProducer);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The field file (.vdb).
   */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

protected:
  vtkLightFieldReader() = default;
  ~vtkLightFieldReader() override = default;

  vlf::LightField MakeField(const vlf::Scene& scene) override;
  int PlannedResolution() override;

  std::string FileName;
};

#endif
