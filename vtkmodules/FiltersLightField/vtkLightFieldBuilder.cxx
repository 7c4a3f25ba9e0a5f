#include "vtkLightFieldBuilder.h"

#include "vtkObjectFactory.h"

#include "field/light_field.h"

vtkStandardNewMacro(vtkLightFieldBuilder);

namespace
{
// The share of the progress range that tracing the subfields takes.
constexpr double traceShare = 0.9;
static_assert(static_cast<int>(vlf::Quality::Draft) == vtkLightFieldBuilder::DRAFT &&
  static_cast<int>(vlf::Quality::Default) == vtkLightFieldBuilder::DEFAULT &&
  static_cast<int>(vlf::Quality::High) == vtkLightFieldBuilder::HIGH);
}

const char* vtkLightFieldBuilder::GetQualityAsString() const
{
  return vlf::toString(static_cast<vlf::Quality>(this->Quality));
}

// The preset's resolution does not depend on the scene (its element size does).
int vtkLightFieldBuilder::PlannedResolution()
{
  return this->Resolution > 0
    ? this->Resolution
    : vlf::FieldParameters::preset(static_cast<vlf::Quality>(this->Quality), vlf::Scene()).resolution;
}

vlf::LightField vtkLightFieldBuilder::MakeField(const vlf::Scene& scene)
{
  vlf::FieldParameters parameters = vlf::FieldParameters::preset(static_cast<vlf::Quality>(this->Quality), scene);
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
  return vlf::buildLightField(scene, parameters, options);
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
