#include "vtkLightFieldProducer.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightFieldDataObject.h"
#include "vtkPolyData.h"
#include "vtkVLFSceneConversion.h"

#include "field/light_field.h"

#include <memory>
#include <string>
#include <utility>

vtkLightFieldProducer::vtkLightFieldProducer()
{
  this->SetPortTypes({ "vtkPolyData" }, { "vtkPolyData", "vtkLightFieldDataObject" });
}

int vtkLightFieldProducer::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* fieldInfo = outputVector->GetInformationObject(1);
  const int resolution = this->PlannedResolution();
  if (resolution > 0)
  {
    fieldInfo->Set(vtkLightFieldDataObject::SUBFIELD_RESOLUTION(), resolution);
  }
  else
  {
    fieldInfo->Remove(vtkLightFieldDataObject::SUBFIELD_RESOLUTION());
  }
  return 1;
}

int vtkLightFieldProducer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* mesh = vtkPolyData::GetData(outputVector, 0);
  vtkLightFieldDataObject* fieldOutput = vtkLightFieldDataObject::GetData(outputVector, 1);
  return this->FillOutputs(outputVector,
    [&]
    {
      vlf::LoadReport report;
      auto scene = std::make_shared<const vlf::Scene>(this->InputScene(input, &report));
      for (const std::string& warning : report.warnings)
      {
        vtkWarningMacro(<< warning);
      }
      auto field = std::make_shared<const vlf::LightField>(this->MakeField(*scene));
      mesh->ShallowCopy(vlf::elementMeshPolyData(*scene, *field));
      fieldOutput->SetField(std::move(field), std::move(scene));
    });
}

vlf::Scene vtkLightFieldProducer::InputScene(vtkPolyData* input, vlf::LoadReport* report)
{
  return vlf::sceneFromPolyData(input, std::string("the scene on the input of ") + this->GetClassName(), true, report);
}

void vtkLightFieldProducer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
