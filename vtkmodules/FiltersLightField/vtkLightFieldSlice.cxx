#include "vtkLightFieldSlice.h"
#include "vtkLightFieldArrays.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLightFieldDataObject.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "field/gather.h"
#include "field/light_field.h"
#include "field/transport.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkLightFieldSlice);

namespace
{
// The direction the slice looks along: Direction, else the one nearest
// DirectionNear; std::invalid_argument naming a bad property.
std::size_t chosenDirection(vtkLightFieldSlice* self, const vlf::DirectionSet& directions)
{
  std::ostringstream problem;
  if (self->GetDirection() >= 0)
  {
    if (static_cast<std::size_t>(self->GetDirection()) < directions.size())
    {
      return static_cast<std::size_t>(self->GetDirection());
    }
    problem << "Direction " << self->GetDirection() << " is out of range: the field has " << directions.size()
            << " directions (0 to " << directions.size() - 1 << ")";
    throw std::invalid_argument(problem.str());
  }
  const double* n = self->GetDirectionNear();
  const glm::dvec3 near(n[0], n[1], n[2]);
  if (!(glm::length(near) > 0.0) || !std::isfinite(glm::length(near)))
  {
    problem << "DirectionNear (" << near.x << ", " << near.y << ", " << near.z
            << ") is not a direction: it must be finite and not zero";
    throw std::invalid_argument(problem.str());
  }
  return directions.nearest(near);
}

// The image lies on the subfield's window, its third axis along d: the
// window at the near side for +w, at the far side for -w (the reverse
// member of the pair sees the crossings the other way round).
void placeOnWindow(vtkImageData* image, const vlf::SubfieldGrid& grid, bool forward, const glm::dvec3& d)
{
  const int n = grid.resolution;
  const glm::dvec3 origin = grid.rayOrigin(0, 0) + (forward ? 0.0 : 2.0 * grid.radius) * grid.w;
  image->SetExtent(0, n - 1, 0, n - 1, 0, 0);
  image->SetOrigin(origin.x, origin.y, origin.z);
  image->SetSpacing(grid.spacing(), grid.spacing(), grid.spacing());
  // Row-major 3x3 whose columns are the image axes.
  const double axes[9] = { grid.u.x, grid.v.x, d.x, grid.u.y, grid.v.y, d.y, grid.u.z, grid.v.z, d.z };
  image->SetDirectionMatrix(axes);
}

// The point arrays: what each ray meets at its CrossingIndex-th crossing.
struct CrossingArrays
{
  explicit CrossingArrays(vtkIdType cells)
    : radiance(vlf::newDoubleArray("radiance", 3, cells))
    , reverse(vlf::newDoubleArray("radiance_reverse", 3, cells))
    , depth(vlf::newDoubleArray("depth", 1, cells))
  {
    element->SetName("element");
    element->SetNumberOfTuples(cells);
    crossings->SetName("crossings");
    crossings->SetNumberOfTuples(cells);
  }

  void SetNone(vtkIdType id)
  {
    const double none[3] = { 0.0, 0.0, 0.0 };
    radiance->SetTypedTuple(id, none);
    reverse->SetTypedTuple(id, none);
    depth->SetValue(id, std::numeric_limits<double>::quiet_NaN());
    element->SetValue(id, -1);
  }

  void AddTo(vtkImageData* image) const
  {
    image->GetPointData()->SetScalars(radiance);
    image->GetPointData()->AddArray(reverse);
    image->GetPointData()->AddArray(depth);
    image->GetPointData()->AddArray(element);
    image->GetPointData()->AddArray(crossings);
  }

  vtkSmartPointer<vtkDoubleArray> radiance, reverse, depth;
  vtkNew<vtkIdTypeArray> element;
  vtkNew<vtkIntArray> crossings;
};

// The direction as field data: its index and its vector.
void addDirection(vtkImageData* image, std::size_t direction, const glm::dvec3& d)
{
  auto directionId = vtkSmartPointer<vtkIdTypeArray>::New();
  directionId->SetName("direction_id");
  directionId->InsertNextValue(static_cast<vtkIdType>(direction));
  auto directionVector = vlf::newDoubleArray("direction", 3, 1);
  directionVector->SetTypedTuple(0, &d.x);
  image->GetFieldData()->AddArray(directionId);
  image->GetFieldData()->AddArray(directionVector);
}
}

vtkLightFieldSlice::vtkLightFieldSlice()
{
  this->SetPortTypes({ "vtkLightFieldDataObject" }, { "vtkImageData" });
}

// Every subfield has the field's resolution: from the producer's information
// before the field is made, else from a field given with SetInputData.
int vtkLightFieldSlice::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inputInfo = inputVector[0]->GetInformationObject(0);
  vtkLightFieldDataObject* input = vtkLightFieldDataObject::GetData(inputVector[0]);
  int n = 0;
  if (inputInfo && inputInfo->Has(vtkLightFieldDataObject::SUBFIELD_RESOLUTION()))
  {
    n = inputInfo->Get(vtkLightFieldDataObject::SUBFIELD_RESOLUTION());
  }
  else if (input && input->HasField())
  {
    n = input->GetResolution();
  }
  if (n > 0)
  {
    const int extent[6] = { 0, n - 1, 0, n - 1, 0, 0 };
    outputVector->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  }
  return 1;
}

int vtkLightFieldSlice::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(outputVector);
  return this->FillOutputs(outputVector,
    [&]
    {
      vtkLightFieldDataObject& input = this->InputField(inputVector);
      const vlf::LightField& field = *input.GetField();
      const std::size_t direction = chosenDirection(this, field.directions);
      // A loaded field decodes its subfields on first use: a file whose
      // pair grids are inconsistent is refused here.
      const vlf::Subfield& subfield = (*field.subfields)[field.directions.pairOf(direction)];
      const bool forward = field.directions.isForward(direction);
      const glm::dvec3 d = forward ? subfield.grid.w : -subfield.grid.w;
      placeOnWindow(image, subfield.grid, forward, d);
      this->FillCrossings(image, *input.GetScene(), field, subfield, forward);
      addDirection(image, direction, d);
    });
}

// Crossings are stored sorted along +w; for -w they are counted from the end.
void vtkLightFieldSlice::FillCrossings(vtkImageData* image, const vlf::Scene& scene, const vlf::LightField& field,
  const vlf::Subfield& subfield, bool forward)
{
  const vlf::SubfieldGrid& grid = subfield.grid;
  const glm::dvec3 d = forward ? grid.w : -grid.w;
  const double windowDepth = 2.0 * grid.radius;
  CrossingArrays arrays(static_cast<vtkIdType>(grid.cellCount()));
  for (std::size_t cell = 0; cell < grid.cellCount(); ++cell)
  {
    if (cell % 4096 == 0)
    {
      this->UpdateProgress(static_cast<double>(cell) / static_cast<double>(grid.cellCount()));
    }
    const auto id = static_cast<vtkIdType>(cell);
    const std::uint32_t begin = subfield.rayStart[cell], end = subfield.rayStart[cell + 1];
    const auto count = static_cast<int>(end - begin);
    arrays.crossings->SetValue(id, count);
    const int k = this->CrossingIndex >= 0 ? this->CrossingIndex : count + this->CrossingIndex;
    if (k < 0 || k >= count)
    {
      arrays.SetNone(id);
      continue;
    }
    const std::uint32_t e = subfield.crossings[forward ? begin + k : end - 1 - k];
    const double alongW =
      vlf::crossingDepth(scene, field.elements, grid, cell, e, scene.normal(field.elements.parent(e)));
    // The side facing d sends light along d.
    const vlf::Side ahead = vlf::sideFacing(scene, field.elements, e, d);
    const vlf::Side behind = ahead == vlf::Front ? vlf::Back : vlf::Front;
    arrays.radiance->SetTypedTuple(id, &field.radiance(e, ahead).x);
    arrays.reverse->SetTypedTuple(id, &field.radiance(e, behind).x);
    arrays.depth->SetValue(id, forward ? alongW : windowDepth - alongW);
    arrays.element->SetValue(id, e);
  }
  arrays.AddTo(image);
}

void vtkLightFieldSlice::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: " << this->Direction << "\n";
  os << indent << "DirectionNear: (" << this->DirectionNear[0] << ", " << this->DirectionNear[1] << ", "
     << this->DirectionNear[2] << ")\n";
  os << indent << "CrossingIndex: " << this->CrossingIndex << "\n";
}
