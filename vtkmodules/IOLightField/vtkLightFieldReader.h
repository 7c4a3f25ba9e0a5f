/**
 * @class   vtkLightFieldReader
 * @brief   reads a light field file written by `vlf build`
 *
 * Input port 0: the scene the field was built for (a vtkPolyData as
 * vtkVLFSceneReader makes it): the file keeps only the crossings and the
 * solution, and the element mesh is rebuilt from the scene. The port is
 * optional: with nothing connected the reader reads the scene itself, from
 * SceneFileName, or when that is empty from the .obj or .vtp file of the
 * field's own name beside it (so that ParaView's File > Open of a field needs
 * nothing else). Outputs as every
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

  ///@{
  /**
   * The scene file (.obj or .vtp) read when nothing is connected to input
   * port 0; empty (the default) for the file beside the field of its name.
   */
  vtkSetStdStringFromCharMacro(SceneFileName);
  vtkGetCharFromStdStringMacro(SceneFileName);
  ///@}

protected:
  vtkLightFieldReader() = default;
  ~vtkLightFieldReader() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  vlf::Scene InputScene(vtkPolyData* input, vlf::LoadReport* report) override;
  vlf::LightField MakeField(const vlf::Scene& scene) override;
  int PlannedResolution() override;

  std::string FileName;
  std::string SceneFileName;
};

#endif
