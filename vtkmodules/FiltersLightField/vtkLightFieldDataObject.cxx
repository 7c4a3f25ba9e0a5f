#include "vtkLightFieldDataObject.h"

#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#include "field/light_field.h"
#include "geometry/scene.h"

vtkStandardNewMacro(vtkLightFieldDataObject);
vtkInformationKeyMacro(vtkLightFieldDataObject, SUBFIELD_RESOLUTION, Integer);

void vtkLightFieldDataObject::SetField(
  std::shared_ptr<const vlf::LightField> field, std::shared_ptr<const vlf::Scene> scene)
{
  if (field == this->Field && scene == this->Scene)
  {
    return;
  }
  this->Field = std::move(field);
  this->Scene = std::move(scene);
  this->Modified();
}

vtkIdType vtkLightFieldDataObject::GetNumberOfElements() const
{
  return this->Field ? static_cast<vtkIdType>(this->Field->elements.size()) : 0;
}

vtkIdType vtkLightFieldDataObject::GetNumberOfDirections() const
{
  return this->Field ? static_cast<vtkIdType>(this->Field->directions.size()) : 0;
}

int vtkLightFieldDataObject::GetResolution() const
{
  return this->Field ? this->Field->parameters.resolution : 0;
}

int vtkLightFieldDataObject::GetNumberOfIterations() const
{
  return this->Field ? this->Field->solution.iterations : 0;
}

vtkIdType vtkLightFieldDataObject::FindDirection(double x, double y, double z) const
{
  return this->Field ? static_cast<vtkIdType>(this->Field->directions.nearest({ x, y, z })) : -1;
}

void vtkLightFieldDataObject::Initialize()
{
  this->Superclass::Initialize();
  this->SetField(nullptr, nullptr);
}

void vtkLightFieldDataObject::ShallowCopy(vtkDataObject* source)
{
  this->Superclass::ShallowCopy(source);
  if (auto* other = vtkLightFieldDataObject::SafeDownCast(source))
  {
    this->SetField(other->Field, other->Scene);
  }
}

void vtkLightFieldDataObject::DeepCopy(vtkDataObject* source)
{
  // The field is immutable, so sharing it is as good as a copy.
  this->Superclass::DeepCopy(source);
  if (auto* other = vtkLightFieldDataObject::SafeDownCast(source))
  {
    this->SetField(other->Field, other->Scene);
  }
}

unsigned long vtkLightFieldDataObject::GetActualMemorySize()
{
  std::size_t bytes = 0;
  if (this->Field)
  {
    const vlf::LightField& field = *this->Field;
    // What is in memory: a loaded field's subfields and transport are made on first use.
    if (const auto* subfields = field.subfields.ifMade())
    {
      for (const vlf::Subfield& subfield : *subfields)
      {
        bytes += subfield.rayStart.size() * sizeof(std::uint32_t) +
          subfield.crossings.size() * sizeof(std::uint32_t);
      }
    }
    if (const vlf::TransportMatrix* transport = field.transport.ifMade())
    {
      bytes += transport->rowStart.size() * sizeof(std::uint64_t) +
        (transport->column.size() + transport->count.size() + transport->crossings.size() +
          transport->escapes.size()) *
          sizeof(std::uint32_t);
    }
    bytes += (field.solution.radiance.size() + field.solution.irradiance.size() +
               field.solution.directIrradiance.size()) *
      sizeof(glm::dvec3);
  }
  return this->Superclass::GetActualMemorySize() + static_cast<unsigned long>(bytes / 1024);
}

vtkLightFieldDataObject* vtkLightFieldDataObject::GetData(vtkInformation* info)
{
  return info ? vtkLightFieldDataObject::SafeDownCast(info->Get(DATA_OBJECT())) : nullptr;
}

vtkLightFieldDataObject* vtkLightFieldDataObject::GetData(vtkInformationVector* vector, int i)
{
  return vtkLightFieldDataObject::GetData(vector->GetInformationObject(i));
}

void vtkLightFieldDataObject::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Elements: " << this->GetNumberOfElements() << "\n";
  os << indent << "Directions: " << this->GetNumberOfDirections() << "\n";
  os << indent << "Resolution: " << this->GetResolution() << "\n";
  os << indent << "Iterations: " << this->GetNumberOfIterations() << "\n";
}
