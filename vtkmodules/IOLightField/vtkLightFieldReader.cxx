#include "vtkLightFieldReader.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightFieldDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkVLFSceneConversion.h"

#include "io/field_file.h"

#include <exception>
#include <memory>

vtkStandardNewMacro(vtkLightFieldReader);

vtkLightFieldReader::vtkLightFieldReader()
{
  this->SetNumberOfOutputPorts(2);
}

vtkPolyData* vtkLightFieldReader::GetElementMesh()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkLightFieldDataObject* vtkLightFieldReader::GetField()
{
  return vtkLightFieldDataObject::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkLightFieldReader::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkLightFieldReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkLightFieldDataObject");
  return 1;
}

// The file's metadata, for the resolution: a file that cannot be read is
// reported by RequestData, which reads it whole.
int vtkLightFieldReader::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  try
  {
    const int resolution = vlf::readFieldFileInfo(this->FileName).parameters.resolution;
    outputVector->GetInformationObject(1)->Set(vtkLightFieldDataObject::SUBFIELD_RESOLUTION(), resolution);
  }
  catch (const std::exception&)
  {
    outputVector->GetInformationObject(1)->Remove(vtkLightFieldDataObject::SUBFIELD_RESOLUTION());
  }
  return 1;
}

int vtkLightFieldReader::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* mesh = vtkPolyData::GetData(outputVector, 0);
  vtkLightFieldDataObject* fieldOutput = vtkLightFieldDataObject::GetData(outputVector, 1);
  mesh->Initialize();
  fieldOutput->Initialize();
  if (this->FileName.empty())
  {
    vtkErrorMacro("no FileName to read");
    return 0;
  }
  return this->RunCore(
    [&]
    {
      auto scene = std::make_shared<const vlf::Scene>(vlf::sceneFromPolyData(
        vtkPolyData::GetData(inputVector[0]), "the scene on the input of vtkLightFieldReader", true));
      auto field = std::make_shared<const vlf::LightField>(vlf::loadLightField(this->FileName, *scene));
      mesh->ShallowCopy(vlf::elementMeshPolyData(*scene, *field));
      fieldOutput->SetField(std::move(field), std::move(scene));
    });
}

void vtkLightFieldReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
}
