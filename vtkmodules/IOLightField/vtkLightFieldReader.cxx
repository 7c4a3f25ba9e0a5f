#include "vtkLightFieldReader.h"

#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkVLFSceneFile.h"

#include "util/error.h"

#include "io/field_file.h"

#include <exception>
#include <filesystem>
#include <stdexcept>

vtkStandardNewMacro(vtkLightFieldReader);

// From the file's metadata: a file that cannot be read is reported by
// RequestData, which reads it whole.
int vtkLightFieldReader::PlannedResolution()
{
  try
  {
    return vlf::readFieldFileInfo(this->FileName).parameters.resolution;
  }
  catch (const std::exception&)
  {
    return 0;
  }
}

int vtkLightFieldReader::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vlf::Scene vtkLightFieldReader::InputScene(vtkPolyData* input, vlf::LoadReport* report)
{
  if (input)
  {
    return this->Superclass::InputScene(input, report);
  }
  if (!this->SceneFileName.empty())
  {
    return vlf::readSceneFile(this->SceneFileName, true, report);
  }
  if (this->FileName.empty())
  {
    throw std::invalid_argument("no FileName to read");
  }
  std::filesystem::path scene = this->FileName;
  for (const char* extension : { ".obj", ".vtp" })
  {
    if (std::filesystem::exists(scene.replace_extension(extension)))
    {
      return vlf::readSceneFile(scene, true, report);
    }
  }
  throw vlf::InputError(this->FileName + ": no scene to rebuild the field's elements from: no scene on input "
                        "port 0, no SceneFileName, and no " + scene.replace_extension(".obj").string() + " or " +
                        scene.replace_extension(".vtp").filename().string() + " beside it");
}

vlf::LightField vtkLightFieldReader::MakeField(const vlf::Scene& scene)
{
  if (this->FileName.empty())
  {
    throw std::invalid_argument("no FileName to read");
  }
  return vlf::loadLightField(this->FileName, scene);
}

void vtkLightFieldReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "SceneFileName: " << this->SceneFileName << "\n";
}
