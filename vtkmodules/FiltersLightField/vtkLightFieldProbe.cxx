#include "vtkLightFieldProbe.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLightFieldDataObject.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "field/gather.h"
#include "field/light_field.h"

#include <cmath>
#include <exception>
#include <numbers>
#include <sstream>
#include <stdexcept>

vtkStandardNewMacro(vtkLightFieldProbe);

namespace
{

struct Ring
{
  std::size_t start, count;
};

// Directions run ring by ring from north to south, eastwards within a ring
// from phi = 0 (directions.h): a ring is a run of equal z.
std::vector<Ring> ringsOf(const vlf::DirectionSet& directions)
{
  std::vector<Ring> rings;
  for (std::size_t i = 0; i < directions.size(); ++i)
  {
    if (rings.empty() || std::abs(directions.direction(i).z - directions.direction(i - 1).z) > 1e-12)
    {
      rings.push_back({ i, 0 });
    }
    ++rings.back().count;
  }
  return rings;
}

double azimuth(const glm::dvec3& d)
{
  const double phi = std::atan2(d.y, d.x);
  return phi < 0.0 ? phi + 2.0 * std::numbers::pi : phi;
}

// Triangles over the direction set: a fan over each polar ring and, between
// consecutive rings, a strip that always advances on the ring whose next
// direction comes first in azimuth. 2 N - 4 triangles, wound outwards.
vtkSmartPointer<vtkCellArray> triangulateSphere(const vlf::DirectionSet& directions)
{
  std::vector<std::array<std::size_t, 3>> triangles;
  const std::vector<Ring> rings = ringsOf(directions);
  auto fan = [&](const Ring& ring)
  {
    for (std::size_t k = 1; k + 1 < ring.count; ++k)
    {
      triangles.push_back({ ring.start, ring.start + k, ring.start + k + 1 });
    }
  };
  fan(rings.front());
  for (std::size_t r = 0; r + 1 < rings.size(); ++r)
  {
    const Ring& a = rings[r];
    const Ring& b = rings[r + 1];
    // Azimuth of the k-th direction of a ring, k = count standing for the
    // first one a turn later.
    auto angle = [&](const Ring& ring, std::size_t k)
    {
      return azimuth(directions.direction(ring.start + k % ring.count)) +
        (k == ring.count ? 2.0 * std::numbers::pi : 0.0);
    };
    std::size_t i = 0, j = 0;
    while (i < a.count || j < b.count)
    {
      const bool advanceA = i < a.count && (j == b.count || angle(a, i + 1) < angle(b, j + 1));
      if (advanceA)
      {
        triangles.push_back({ a.start + i, a.start + (i + 1) % a.count, b.start + j % b.count });
        ++i;
      }
      else
      {
        triangles.push_back({ a.start + i % a.count, b.start + (j + 1) % b.count, b.start + j });
        ++j;
      }
    }
  }
  fan(rings.back());

  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(static_cast<vtkIdType>(triangles.size()), 3 * static_cast<vtkIdType>(triangles.size()));
  for (auto [p, q, s] : triangles)
  {
    const glm::dvec3 &a = directions.direction(p), &b = directions.direction(q), &c = directions.direction(s);
    if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0.0)
    {
      std::swap(q, s);
    }
    const vtkIdType ids[3] = { static_cast<vtkIdType>(p), static_cast<vtkIdType>(q), static_cast<vtkIdType>(s) };
    cells->InsertNextCell(3, ids);
  }
  return cells;
}

vtkSmartPointer<vtkDoubleArray> newRadianceArray(vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("incoming_radiance");
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(tuples);
  return array;
}

vtkSmartPointer<vtkIdTypeArray> newDirectionArray(vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName("direction_id");
  array->SetNumberOfTuples(tuples);
  return array;
}

} // namespace

vtkLightFieldProbe::vtkLightFieldProbe()
{
  this->SetPortTypes({ "vtkLightFieldDataObject" }, { "vtkPolyData", "vtkImageData" });
}

int vtkLightFieldProbe::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int rows = this->ImageHeight;
  const double spacing = 180.0 / rows;
  const int extent[6] = { 0, 2 * rows - 1, 0, rows - 1, 0, 0 };
  const double origin[3] = { -180.0 + 0.5 * spacing, -90.0 + 0.5 * spacing, 0.0 };
  const double spacings[3] = { spacing, spacing, spacing };
  vtkInformation* info = outputVector->GetInformationObject(1);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  info->Set(vtkDataObject::SPACING(), spacings, 3);
  return 1;
}

namespace
{
// Port 0: a sphere of `radius` around `point`, a vertex per direction d with
// the radiance arriving along -d (seen looking out along d).
void fillSphere(vtkPolyData* sphere, const vlf::DirectionSet& directions, const glm::dvec3& point, double radius,
  const std::vector<glm::dvec3>& incoming)
{
  const auto count = static_cast<vtkIdType>(directions.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  auto sphereRadiance = newRadianceArray(count);
  auto sphereDirection = newDirectionArray(count);
  for (std::size_t i = 0; i < directions.size(); ++i)
  {
    const glm::dvec3 p = point + radius * directions.direction(i);
    const std::size_t travel = directions.antipode(i);
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, p.x, p.y, p.z);
    sphereRadiance->SetTuple(id, &incoming[travel].x);
    sphereDirection->SetValue(id, static_cast<vtkIdType>(travel));
  }
  sphere->SetPoints(points);
  sphere->SetPolys(triangulateSphere(directions));
  sphere->GetPointData()->SetScalars(sphereRadiance);
  sphere->GetPointData()->AddArray(sphereDirection);
}

// Port 1: the same as a longitude-latitude image of `rows` rows.
void fillLatLong(
  vtkImageData* image, const vlf::DirectionSet& directions, int rows, const std::vector<glm::dvec3>& incoming)
{
  const int columns = 2 * rows;
  const double spacing = 180.0 / rows;
  image->SetExtent(0, columns - 1, 0, rows - 1, 0, 0);
  image->SetOrigin(-180.0 + 0.5 * spacing, -90.0 + 0.5 * spacing, 0.0);
  image->SetSpacing(spacing, spacing, spacing);
  const vtkIdType pixels = static_cast<vtkIdType>(columns) * rows;
  auto imageRadiance = newRadianceArray(pixels);
  auto imageDirection = newDirectionArray(pixels);
  for (int row = 0; row < rows; ++row)
  {
    const double latitude = ((row + 0.5) / rows - 0.5) * std::numbers::pi;
    for (int column = 0; column < columns; ++column)
    {
      const double longitude = ((column + 0.5) / columns - 0.5) * 2.0 * std::numbers::pi;
      const glm::dvec3 sight(-std::cos(latitude) * std::sin(longitude), std::sin(latitude),
        std::cos(latitude) * std::cos(longitude));
      const std::size_t travel = directions.nearest(-sight);
      const vtkIdType pixel = static_cast<vtkIdType>(row) * columns + column;
      imageRadiance->SetTuple(pixel, &incoming[travel].x);
      imageDirection->SetValue(pixel, static_cast<vtkIdType>(travel));
    }
  }
  image->GetPointData()->SetScalars(imageRadiance);
  image->GetPointData()->AddArray(imageDirection);
}
}

int vtkLightFieldProbe::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* sphere = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* image = vtkImageData::GetData(outputVector, 1);
  return this->FillOutputs(outputVector,
    [&]
    {
      vtkLightFieldDataObject& input = this->InputField(inputVector);
      const glm::dvec3 point(this->Point[0], this->Point[1], this->Point[2]);
      if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
      {
        std::ostringstream problem;
        problem << "Point (" << point.x << ", " << point.y << ", " << point.z << ") is not finite";
        throw std::invalid_argument(problem.str());
      }
      // A loaded field decodes its subfields on first use: a file whose pair
      // grids are inconsistent is refused here.
      const vlf::LightField& field = *input.GetField();
      const std::vector<glm::dvec3> incoming = vlf::FieldGather(*input.GetScene(), field).incomingAll(point);
      fillSphere(sphere, field.directions, point, this->Radius, incoming);
      this->UpdateProgress(0.5);
      fillLatLong(image, field.directions, this->ImageHeight, incoming);
    });
}

void vtkLightFieldProbe::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Point: (" << this->Point[0] << ", " << this->Point[1] << ", " << this->Point[2] << ")\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "ImageHeight: " << this->ImageHeight << "\n";
}
