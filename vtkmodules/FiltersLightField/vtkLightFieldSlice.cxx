#include "vtkLightFieldSlice.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLightFieldDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "field/gather.h"
#include "field/light_field.h"

#include <cmath>
#include <exception>
#include <limits>

vtkStandardNewMacro(vtkLightFieldSlice);

namespace
{
vtkSmartPointer<vtkDoubleArray> newDoubleArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}
}

vtkLightFieldSlice::vtkLightFieldSlice() = default;

vtkImageData* vtkLightFieldSlice::GetOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

int vtkLightFieldSlice::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
  return 1;
}

int vtkLightFieldSlice::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(outputVector);
  image->Initialize();
  vtkLightFieldDataObject* input = this->GetInputField(inputVector);
  if (!input)
  {
    return 0;
  }
  const vlf::Scene& scene = *input->GetScene();
  const vlf::LightField& field = *input->GetField();
  const vlf::DirectionSet& directions = field.directions;

  std::size_t direction;
  if (this->Direction >= 0)
  {
    if (static_cast<std::size_t>(this->Direction) >= directions.size())
    {
      vtkErrorMacro("Direction " << this->Direction << " is out of range: the field has " << directions.size()
                                 << " directions (0 to " << directions.size() - 1 << ")");
      return 0;
    }
    direction = static_cast<std::size_t>(this->Direction);
  }
  else
  {
    const glm::dvec3 near(this->DirectionNear[0], this->DirectionNear[1], this->DirectionNear[2]);
    if (!(glm::length(near) > 0.0) || !std::isfinite(glm::length(near)))
    {
      vtkErrorMacro("DirectionNear (" << near.x << ", " << near.y << ", " << near.z
                                      << ") is not a direction: it must be finite and not zero");
      return 0;
    }
    direction = directions.nearest(near);
  }

  const vlf::FieldGather gather(scene, field);
  // A loaded field decodes its subfields on first use: a file whose pair
  // grids are inconsistent is refused here.
  const vlf::Subfield* decoded = nullptr;
  try
  {
    decoded = &(*field.subfields)[gather.pairOf(direction)];
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  const vlf::Subfield& subfield = *decoded;
  const vlf::SubfieldGrid& grid = subfield.grid;
  // Crossings are stored sorted along +w; the reverse member of the pair
  // sees them the other way round, from the window at the far side.
  const bool forward = gather.isForward(direction);
  const glm::dvec3 d = forward ? grid.w : -grid.w;
  const double windowDepth = 2.0 * grid.radius;
  const int n = grid.resolution;

  const glm::dvec3 origin = grid.rayOrigin(0, 0) + (forward ? 0.0 : windowDepth) * grid.w;
  image->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  image->SetOrigin(origin.x, origin.y, origin.z);
  image->SetSpacing(grid.spacing(), grid.spacing(), grid.spacing());
  // Row-major 3x3 whose columns are the image axes.
  const double axes[9] = { grid.u.x, grid.v.x, d.x, grid.u.y, grid.v.y, d.y, grid.u.z, grid.v.z, d.z };
  image->SetDirectionMatrix(axes);

  const vtkIdType cells = static_cast<vtkIdType>(grid.cellCount());
  auto radiance = newDoubleArray("radiance", 3, cells);
  auto reverse = newDoubleArray("radiance_reverse", 3, cells);
  auto depth = newDoubleArray("depth", 1, cells);
  auto element = vtkSmartPointer<vtkIdTypeArray>::New();
  element->SetName("element");
  element->SetNumberOfTuples(cells);
  auto crossings = vtkSmartPointer<vtkIntArray>::New();
  crossings->SetName("crossings");
  crossings->SetNumberOfTuples(cells);

  const double none[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t cell = 0; cell < grid.cellCount(); ++cell)
  {
    if (cell % 4096 == 0)
    {
      this->UpdateProgress(static_cast<double>(cell) / static_cast<double>(grid.cellCount()));
    }
    const auto id = static_cast<vtkIdType>(cell);
    const std::uint32_t begin = subfield.rayStart[cell], end = subfield.rayStart[cell + 1];
    const auto count = static_cast<int>(end - begin);
    crossings->SetValue(id, count);
    const int k = this->CrossingIndex >= 0 ? this->CrossingIndex : count + this->CrossingIndex;
    if (k < 0 || k >= count)
    {
      radiance->SetTypedTuple(id, none);
      reverse->SetTypedTuple(id, none);
      depth->SetValue(id, std::numeric_limits<double>::quiet_NaN());
      element->SetValue(id, -1);
      continue;
    }
    const std::uint32_t e = subfield.crossings[forward ? begin + k : end - 1 - k];
    const double alongW = vlf::crossingDepth(scene, field.elements, grid, cell, e);
    // The side facing d sends light along d.
    const vlf::Side ahead =
      glm::dot(scene.normal(field.elements.parent(e)), d) >= 0.0 ? vlf::Front : vlf::Back;
    const vlf::Side behind = ahead == vlf::Front ? vlf::Back : vlf::Front;
    radiance->SetTypedTuple(id, &field.radiance(e, ahead).x);
    reverse->SetTypedTuple(id, &field.radiance(e, behind).x);
    depth->SetValue(id, forward ? alongW : windowDepth - alongW);
    element->SetValue(id, e);
  }
  image->GetPointData()->SetScalars(radiance);
  image->GetPointData()->AddArray(reverse);
  image->GetPointData()->AddArray(depth);
  image->GetPointData()->AddArray(element);
  image->GetPointData()->AddArray(crossings);

  auto directionId = vtkSmartPointer<vtkIdTypeArray>::New();
  directionId->SetName("direction_id");
  directionId->InsertNextValue(static_cast<vtkIdType>(direction));
  auto directionVector = newDoubleArray("direction", 3, 1);
  directionVector->SetTypedTuple(0, &d.x);
  image->GetFieldData()->AddArray(directionId);
  image->GetFieldData()->AddArray(directionVector);

  vtkInformation* info = outputVector->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), image->GetExtent(), 6);
  return 1;
}

void vtkLightFieldSlice::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: " << this->Direction << "\n";
  os << indent << "DirectionNear: (" << this->DirectionNear[0] << ", " << this->DirectionNear[1] << ", "
     << this->DirectionNear[2] << ")\n";
  os << indent << "CrossingIndex: " << this->CrossingIndex << "\n";
}
