#include "vtkLightFieldBuilder.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightFieldDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkVLFSceneConversion.h"

#include "field/light_field.h"

#include <memory>

vtkStandardNewMacro(vtkLightFieldBuilder);

namespace
{
// The share of the progress range that tracing the subfields takes.
constexpr double traceShare = 0.9;
static_assert(static_cast<int>(vlf::Quality::Draft) == vtkLightFieldBuilder::DRAFT &&
  static_cast<int>(vlf::Quality::Default) == vtkLightFieldBuilder::DEFAULT &&
  static_cast<int>(vlf::Quality::High) == vtkLightFieldBuilder::HIGH);
}

vtkLightFieldBuilder::vtkLightFieldBuilder()
{
  this->SetNumberOfOutputPorts(2);
}

const char* vtkLightFieldBuilder::GetQualityAsString() const
{
  switch (this->Quality)
  {
    case DRAFT:
      return "draft";
    case HIGH:
      return "high";
    default:
      return "default";
  }
}

vtkPolyData* vtkLightFieldBuilder::GetElementMesh()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkLightFieldDataObject* vtkLightFieldBuilder::GetField()
{
  return vtkLightFieldDataObject::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkLightFieldBuilder::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkLightFieldBuilder::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkLightFieldDataObject");
  return 1;
}

int vtkLightFieldBuilder::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The preset's resolution does not depend on the scene (its element size does).
  const int resolution = this->Resolution > 0
    ? this->Resolution
    : vlf::FieldParameters::preset(static_cast<vlf::Quality>(this->Quality), vlf::Scene()).resolution;
  outputVector->GetInformationObject(1)->Set(vtkLightFieldDataObject::SUBFIELD_RESOLUTION(), resolution);
  return 1;
}

int vtkLightFieldBuilder::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* mesh = vtkPolyData::GetData(outputVector, 0);
  vtkLightFieldDataObject* fieldOutput = vtkLightFieldDataObject::GetData(outputVector, 1);
  mesh->Initialize();
  fieldOutput->Initialize();
  return this->RunCore(
    [&]
    {
      vlf::LoadReport report;
      auto scene = std::make_shared<const vlf::Scene>(
        vlf::sceneFromPolyData(input, "the scene on the input of vtkLightFieldBuilder", true, &report));
      for (const std::string& warning : report.warnings)
      {
        vtkWarningMacro(<< warning);
      }
      vlf::FieldParameters parameters =
        vlf::FieldParameters::preset(static_cast<vlf::Quality>(this->Quality), *scene);
      if (this->Directions > 0)
      {
        parameters.directions = static_cast<std::size_t>(this->Directions);
      }
      if (this->Resolution > 0)
      {
        parameters.resolution = this->Resolution;
      }
      if (this->ElementSize > 0.0)
      {
        parameters.elementSize = this->ElementSize;
      }
      if (this->Tolerance > 0.0)
      {
        parameters.tolerance = this->Tolerance;
      }
      if (this->DirectSamples >= 0)
      {
        parameters.directSamples = this->DirectSamples;
      }
      vlf::BuildOptions options;
      if (this->MemoryLimit > 0)
      {
        options.memoryLimit = this->MemoryLimit;
      }
      options.quiet = !this->PrintProgress;
      options.observer = this->MakeProgressObserver(0.0, traceShare);
      auto field = std::make_shared<const vlf::LightField>(vlf::buildLightField(*scene, parameters, options));
      mesh->ShallowCopy(vlf::elementMeshPolyData(*scene, *field));
      fieldOutput->SetField(std::move(field), std::move(scene));
    });
}

void vtkLightFieldBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Quality: " << this->GetQualityAsString() << "\n";
  os << indent << "Directions: " << this->Directions << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "DirectSamples: " << this->DirectSamples << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
  os << indent << "PrintProgress: " << (this->PrintProgress ? "on" : "off") << "\n";
}
