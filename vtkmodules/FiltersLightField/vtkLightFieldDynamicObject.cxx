#include "vtkLightFieldDynamicObject.h"
#include "vtkLightFieldArrays.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkLightFieldDataObject.h"
#include "vtkLinearTransform.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkVLFSceneConversion.h"

#include "object/dynamic_object.h"
#include "geometry/embree_scene.h"
#include "field/light_field.h"
#include "object/energy.h"
#include "object/field_update.h"
#include "object/placement.h"
#include "object/shading.h"
#include "object/shadows.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

vtkStandardNewMacro(vtkLightFieldDynamicObject);

static_assert(static_cast<int>(vlf::ObjectShadingMode::Simple) == vtkLightFieldDynamicObject::SHADING_SIMPLE &&
  static_cast<int>(vlf::ObjectShadingMode::Advanced) == vtkLightFieldDynamicObject::SHADING_ADVANCED &&
  static_cast<int>(vlf::ObjectShadingMode::Full) == vtkLightFieldDynamicObject::SHADING_FULL &&
  static_cast<int>(vlf::ObjectShadingMode::Field) == vtkLightFieldDynamicObject::SHADING_FIELD);
static_assert(static_cast<int>(vlf::ObjectShadowMode::None) == vtkLightFieldDynamicObject::SHADOWS_NONE &&
  static_cast<int>(vlf::ObjectShadowMode::Hard) == vtkLightFieldDynamicObject::SHADOWS_HARD &&
  static_cast<int>(vlf::ObjectShadowMode::Soft) == vtkLightFieldDynamicObject::SHADOWS_SOFT &&
  static_cast<int>(vlf::ObjectShadowMode::Full) == vtkLightFieldDynamicObject::SHADOWS_FULL &&
  static_cast<int>(vlf::ObjectShadowMode::Field) == vtkLightFieldDynamicObject::SHADOWS_FIELD);

namespace
{
using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// M = T * Rz * Ry * Rx * s: the scale from the columns' mean length, the
// angles from the rotation's third row and first column.
vlf::ObjectTransform decompose(vtkMatrix4x4* m)
{
  vlf::ObjectTransform t;
  glm::dmat3 r;
  double scale = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const glm::dvec3 column(m->GetElement(0, c), m->GetElement(1, c), m->GetElement(2, c));
    const double length = glm::length(column);
    scale += length / 3.0;
    for (int row = 0; row < 3; ++row)
    {
      r[c][row] = length > 0.0 ? column[row] / length : 0.0;
    }
  }
  t.scale = scale;
  const double toDegrees = 180.0 / std::numbers::pi;
  // r[column][row]
  const double sy = std::clamp(-r[0][2], -1.0, 1.0);
  t.rotationDegrees.y = std::asin(sy) * toDegrees;
  if (std::abs(sy) < 1.0 - 1e-12)
  {
    t.rotationDegrees.x = std::atan2(r[1][2], r[2][2]) * toDegrees;
    t.rotationDegrees.z = std::atan2(r[0][1], r[0][0]) * toDegrees;
  }
  else
  {
    t.rotationDegrees.x = std::atan2(-r[2][1], r[1][1]) * toDegrees;
    t.rotationDegrees.z = 0.0;
  }
  t.translation = { m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3) };
  return t;
}

bool sameTransform(const vlf::ObjectTransform& a, const vlf::ObjectTransform& b)
{
  return a.scale == b.scale && a.rotationDegrees == b.rotationDegrees && a.translation == b.translation;
}

// Where the filter's properties put the object: its Transform decomposed,
// or Scale, Rotation and Translation.
vlf::ObjectTransform transformOf(vtkLightFieldDynamicObject* self)
{
  vlf::ObjectTransform transform;
  if (vtkLinearTransform* t = self->GetTransform())
  {
    transform = decompose(t->GetMatrix());
  }
  else
  {
    const double* r = self->GetRotation();
    const double* p = self->GetTranslation();
    transform.scale = self->GetScale();
    transform.rotationDegrees = { r[0], r[1], r[2] };
    transform.translation = { p[0], p[1], p[2] };
  }
  transform.validate();
  return transform;
}

// Irradiance and radiance on the front of the object at (u, v) of triangle t,
// interpolated between its shading samples.
void objectLightAt(const vlf::DynamicObject& object, const vlf::ObjectLighting& lighting, std::uint32_t t, double u,
  double v, glm::dvec3& e, glm::dvec3& l)
{
  const vlf::DynamicObject::Interpolation in = object.interpolation(t, u, v);
  e = l = glm::dvec3(0.0);
  for (int k = 0; k < 3; ++k)
  {
    e += in.weight[k] * lighting.irradiance[2 * in.sample[k]];
    l += in.weight[k] * lighting.radiance[2 * in.sample[k]];
  }
}

// The area-weighted mean of the cell array `cellValues` around each point.
vtkSmartPointer<vtkDoubleArray> pointMean(
  vtkPolyData* mesh, vtkDataArray* cellValues, const std::vector<double>& cellArea, const char* name)
{
  const vtkIdType pointCount = mesh->GetNumberOfPoints();
  std::vector<glm::dvec3> sum(static_cast<std::size_t>(pointCount), glm::dvec3(0.0));
  std::vector<double> weight(static_cast<std::size_t>(pointCount), 0.0);
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  vtkIdType e = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++e)
  {
    const double area = cellArea[static_cast<std::size_t>(e)];
    const glm::dvec3 value = vlf::tuple3(cellValues, e);
    for (vtkIdType k = 0; k < npts; ++k)
    {
      sum[static_cast<std::size_t>(pts[k])] += area * value;
      weight[static_cast<std::size_t>(pts[k])] += area;
    }
  }
  auto mean = vlf::newDoubleArray(name, 3, pointCount);
  for (vtkIdType p = 0; p < pointCount; ++p)
  {
    const auto i = static_cast<std::size_t>(p);
    vlf::setTuple3(mean, p, weight[i] > 0.0 ? sum[i] / weight[i] : glm::dvec3(0.0));
  }
  return mean;
}

vtkSmartPointer<vtkDoubleArray> oneValue(const char* name, double value)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  return array;
}

// A column's one value: the sum of a quantity's three channels, or the
// number itself (implicit, so that a row of the table names the quantity alone).
struct Total
{
  Total(const glm::dvec3& channels)
    : value(channels.x + channels.y + channels.z)
  {
  }
  Total(double number)
    : value(number)
  {
  }
  double value;
};
} // namespace

// What is kept between executions.
struct vtkLightFieldDynamicObject::Cache
{
  // The static side, while the input field is the same.
  std::shared_ptr<const vlf::LightField> field;
  std::shared_ptr<const vlf::Scene> scene;
  std::unique_ptr<vlf::EmbreeScene> embree;
  std::unique_ptr<vlf::ObjectShading> shading;
  std::unique_ptr<vlf::FieldCoupling> coupling; // reads *shading: declared after it, reset before it
  vtkSmartPointer<vtkPolyData> elementMesh;
  std::vector<double> elementArea;         // per cell of elementMesh: the area it weighs
  std::vector<std::uint32_t> cellElement; // per cell of elementMesh: its element

  // The object, while its polydata and look are the same.
  vtkMTimeType objectTime = 0;
  vtkPolyData* objectInput = nullptr;
  std::optional<glm::dvec3> colour;
  double spacing = 0.0;
  std::unique_ptr<vlf::DynamicObject> object;

  // Where this execution puts it.
  vlf::ObjectTransform transform;

  // Its light and its changes to the scene, while the object, its place and
  // the modes are the same.
  bool placed = false;
  vlf::ObjectTransform placedAt;
  int placedShading = -1, placedShadows = -1;
  vlf::ObjectPlacement placement;
  bool placedNow = false; // by this execution
};

vtkLightFieldDynamicObject::vtkLightFieldDynamicObject()
  : State(std::make_unique<Cache>())
{
  // The core's defaults.
  this->ShadingMode = static_cast<int>(vlf::ObjectShadingSettings{}.mode);
  this->ShadowMode = static_cast<int>(vlf::ObjectShadowSettings{}.mode);
  this->SetPortTypes({ "vtkLightFieldDataObject", "vtkPolyData" }, { "vtkPolyData", "vtkPolyData", "vtkTable" });
}

vtkLightFieldDynamicObject::~vtkLightFieldDynamicObject()
{
  this->SetTransform(nullptr);
}

vtkCxxSetObjectMacro(vtkLightFieldDynamicObject, Transform, vtkLinearTransform);

vtkMTimeType vtkLightFieldDynamicObject::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Transform)
  {
    time = std::max(time, this->Transform->GetMTime());
  }
  return time;
}

const char* vtkLightFieldDynamicObject::GetShadingModeAsString() const
{
  return vlf::toString(static_cast<vlf::ObjectShadingMode>(this->ShadingMode));
}

const char* vtkLightFieldDynamicObject::GetShadowModeAsString() const
{
  return vlf::toString(static_cast<vlf::ObjectShadowMode>(this->ShadowMode));
}

void vtkLightFieldDynamicObject::SetObjectData(vtkPolyData* object)
{
  this->SetInputDataInternal(1, object);
}

int vtkLightFieldDynamicObject::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const Clock::time_point start = Clock::now();
  vtkPolyData* objectOut = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* meshOut = vtkPolyData::GetData(outputVector, 1);
  vtkTable* energyOut = vtkTable::GetData(outputVector, 2);
  this->Last = LastExecution{};
  return this->FillOutputs(outputVector,
    [&]
    {
      vtkLightFieldDataObject& input = this->InputField(inputVector);
      vtkPolyData* objectIn = vtkPolyData::GetData(inputVector[1]);
      if (!objectIn)
      {
        throw std::invalid_argument("no object on input port 1");
      }
      this->UpdateStaticSide(&input);
      this->UpdateObject(objectIn);
      this->PlaceObject();
      this->FillObjectOutput(objectOut);
      this->FillElementOutput(meshOut);
      this->Last.updateMs = millisecondsSince(start);
      this->FillEnergyOutput(energyOut);
    });
}

// The static side, kept while the input field is the same: the Embree scene,
// the object shading's gathers and lights, the field coupling over them, the
// base element mesh.
void vtkLightFieldDynamicObject::UpdateStaticSide(vtkLightFieldDataObject* input)
{
  Cache& c = *this->State;
  if (c.shading && c.field == input->GetField() && c.scene == input->GetScene())
  {
    return;
  }
  auto forget = [&c]
  {
    // In reverse order of dependence: the coupling reads the shading, which
    // reads the Embree scene, the scene and the field.
    c.placed = false;
    c.coupling.reset();
    c.shading.reset();
    c.embree.reset();
    c.elementMesh = nullptr;
    c.field.reset();
    c.scene.reset();
  };
  forget();
  try
  {
    c.field = input->GetField();
    c.scene = input->GetScene();
    c.embree = std::make_unique<vlf::EmbreeScene>(*c.scene);
    c.shading = std::make_unique<vlf::ObjectShading>(*c.scene, *c.field, *c.embree);
    c.coupling = std::make_unique<vlf::FieldCoupling>(*c.shading);
    c.elementMesh = vlf::elementMeshPolyData(*c.scene, *c.field);
    const vtkIdType cells = c.elementMesh->GetNumberOfCells();
    vtkDataArray* elementId = c.elementMesh->GetCellData()->GetArray("element_id");
    vtkDataArray* triangleId = c.elementMesh->GetCellData()->GetArray("triangle_id");
    c.cellElement.assign(static_cast<std::size_t>(cells), 0);
    c.elementArea.assign(static_cast<std::size_t>(cells), 0.0);
    for (vtkIdType cell = 0; cell < cells; ++cell)
    {
      const auto e = static_cast<std::size_t>(elementId->GetTuple1(cell));
      c.cellElement[static_cast<std::size_t>(cell)] = static_cast<std::uint32_t>(e);
      // A cluster's triangle weighs its own area in the points' means.
      c.elementArea[static_cast<std::size_t>(cell)] =
        c.field->elements.areaIn(*c.scene, e, static_cast<std::size_t>(triangleId->GetTuple1(cell)));
    }
  }
  catch (...)
  {
    forget();
    throw;
  }
}

// The object, rebuilt when its polydata or look changed, moved otherwise.
void vtkLightFieldDynamicObject::UpdateObject(vtkPolyData* objectIn)
{
  Cache& c = *this->State;
  std::optional<glm::dvec3> colour;
  if (this->UseColor)
  {
    colour = glm::dvec3(this->Color[0], this->Color[1], this->Color[2]);
  }
  c.transform = transformOf(this);
  if (c.object && c.objectInput == objectIn && c.objectTime == objectIn->GetMTime() && c.colour == colour &&
    c.spacing == this->SampleSpacing)
  {
    if (!sameTransform(c.object->transform(), c.transform))
    {
      c.object->moveTo(c.transform);
      c.placed = false;
    }
    return;
  }
  c.object.reset();
  c.placed = false;
  vtkNew<vtkPolyData> withReflectance;
  withReflectance->ShallowCopy(objectIn);
  if (!objectIn->GetCellData()->GetArray("reflectance"))
  {
    auto reflectance = vlf::newDoubleArray("reflectance", 3, objectIn->GetNumberOfCells());
    for (vtkIdType i = 0; i < objectIn->GetNumberOfCells(); ++i)
    {
      reflectance->SetTuple(i, this->DefaultReflectance);
    }
    withReflectance->GetCellData()->AddArray(reflectance);
  }
  vlf::LoadReport report;
  vlf::Scene mesh =
    vlf::sceneFromPolyData(withReflectance, "the object on input port 1 of vtkLightFieldDynamicObject", false, &report);
  for (const std::string& warning : report.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  c.object = std::make_unique<vlf::DynamicObject>(std::move(mesh), "object", c.transform, colour, this->SampleSpacing);
  c.objectInput = objectIn;
  c.objectTime = objectIn->GetMTime();
  c.colour = colour;
  c.spacing = this->SampleSpacing;
}

// Its light and its changes to the scene, in one call for every combination
// of modes; kept until the object moves, changes, or a mode changes.
void vtkLightFieldDynamicObject::PlaceObject()
{
  Cache& c = *this->State;
  c.placedNow = false;
  if (!c.placed || c.placedShading != this->ShadingMode || c.placedShadows != this->ShadowMode ||
    !sameTransform(c.placedAt, c.transform))
  {
    c.placed = false;
    vlf::ObjectShadingSettings shading;
    shading.mode = static_cast<vlf::ObjectShadingMode>(this->ShadingMode);
    vlf::ObjectShadowSettings shadows;
    shadows.mode = static_cast<vlf::ObjectShadowMode>(this->ShadowMode);
    const Clock::time_point start = Clock::now();
    c.placement = vlf::placeObjectInField(*c.coupling, *c.object, shading, shadows);
    this->Last.shadingMs = millisecondsSince(start);
    ++this->PlacementCount;
    c.placed = c.placedNow = true;
    c.placedAt = c.transform;
    c.placedShading = this->ShadingMode;
    c.placedShadows = this->ShadowMode;
  }
  if (const std::optional<vlf::FieldUpdate>& update = c.placement.update)
  {
    this->Last.iterations = update->iterations;
    if (c.placedNow)
    {
      this->Last.cutMs = 1e3 * update->secondsCut;
      this->Last.directMs = 1e3 * update->secondsDirect;
      this->Last.solveMs = 1e3 * update->secondsSolve;
    }
  }
  this->Last.evaluatedSides = static_cast<vtkIdType>(c.placement.changes.evaluated);
  this->Last.skippedSides = static_cast<vtkIdType>(c.placement.changes.skipped);
}

// Port 0: the object in world space, each triangle cut into Subdivisions^2.
void vtkLightFieldDynamicObject::FillObjectOutput(vtkPolyData* output)
{
  const vlf::DynamicObject& object = *this->State->object;
  const vlf::ObjectLighting& lighting = this->State->placement.lighting;
  const vlf::Scene& world = object.mesh();
  const int n = this->Subdivisions;
  const auto triangles = static_cast<vtkIdType>(world.triangleCount());
  const vtkIdType pointsPerTriangle = (n + 1) * (n + 2) / 2;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(triangles * pointsPerTriangle);
  auto pointIrradiance = vlf::newDoubleArray("irradiance", 3, triangles * pointsPerTriangle);
  auto pointRadiance = vlf::newDoubleArray("radiance", 3, triangles * pointsPerTriangle);
  auto cellIrradiance = vlf::newDoubleArray("irradiance", 3, triangles * n * n);
  auto cellRadiance = vlf::newDoubleArray("radiance", 3, triangles * n * n);
  auto triangleId = vtkSmartPointer<vtkIdTypeArray>::New();
  triangleId->SetName("triangle_id");
  triangleId->SetNumberOfTuples(triangles * n * n);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(triangles * n * n, 3 * triangles * n * n);
  // Lattice point (i, j) of a triangle: u = i / n, v = j / n, i + j <= n.
  auto latticeIndex = [n](int i, int j) { return static_cast<vtkIdType>(j * (n + 1) - j * (j - 1) / 2 + i); };
  vtkIdType cell = 0;
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    const auto tri = static_cast<std::uint32_t>(t);
    const glm::dvec3 a = world.vertex(tri, 0), b = world.vertex(tri, 1), cc = world.vertex(tri, 2);
    const vtkIdType first = t * pointsPerTriangle;
    glm::dvec3 e, l;
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i + j <= n; ++i)
      {
        const double u = double(i) / n, v = double(j) / n;
        const glm::dvec3 p = (1.0 - u - v) * a + u * b + v * cc;
        const vtkIdType id = first + latticeIndex(i, j);
        points->SetPoint(id, p.x, p.y, p.z);
        objectLightAt(object, lighting, tri, u, v, e, l);
        vlf::setTuple3(pointIrradiance, id, e);
        vlf::setTuple3(pointRadiance, id, l);
      }
    }
    auto addCell = [&](vtkIdType p0, vtkIdType p1, vtkIdType p2, double u, double v)
    {
      const vtkIdType ids[3] = { first + p0, first + p1, first + p2 };
      cells->InsertNextCell(3, ids);
      objectLightAt(object, lighting, tri, u, v, e, l);
      vlf::setTuple3(cellIrradiance, cell, e);
      vlf::setTuple3(cellRadiance, cell, l);
      triangleId->SetValue(cell, t);
      ++cell;
    };
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i + j < n; ++i)
      {
        addCell(latticeIndex(i, j), latticeIndex(i + 1, j), latticeIndex(i, j + 1), (i + 1.0 / 3) / n,
          (j + 1.0 / 3) / n);
        if (i + j + 1 < n)
        {
          addCell(latticeIndex(i + 1, j), latticeIndex(i + 1, j + 1), latticeIndex(i, j + 1), (i + 2.0 / 3) / n,
            (j + 2.0 / 3) / n);
        }
      }
    }
  }
  output->SetPoints(points);
  output->SetPolys(cells);
  output->GetPointData()->AddArray(pointIrradiance);
  output->GetPointData()->AddArray(pointRadiance);
  output->GetPointData()->SetActiveScalars("radiance");
  output->GetCellData()->AddArray(cellIrradiance);
  output->GetCellData()->AddArray(cellRadiance);
  output->GetCellData()->AddArray(triangleId);
}

// Port 1: the element mesh with the object's changes, and what they cost.
void vtkLightFieldDynamicObject::FillElementOutput(vtkPolyData* output)
{
  const Clock::time_point start = Clock::now();
  const Cache& c = *this->State;
  const vlf::ElementChanges& changes = c.placement.changes;
  vtkPolyData* base = c.elementMesh;
  output->CopyStructure(base);
  output->GetCellData()->PassData(base->GetCellData());
  const vtkIdType cells = base->GetNumberOfCells();
  vtkDataArray* baseFront = base->GetCellData()->GetArray("radiance_front");
  vtkDataArray* baseBack = base->GetCellData()->GetArray("radiance_back");
  vtkDataArray* baseIrradiance = base->GetCellData()->GetArray("irradiance_front");
  auto front = vlf::newDoubleArray("radiance_front", 3, cells);
  auto back = vlf::newDoubleArray("radiance_back", 3, cells);
  auto changeFront = vlf::newDoubleArray("radiance_change_front", 3, cells);
  auto changeBack = vlf::newDoubleArray("radiance_change_back", 3, cells);
  auto irradiance = vlf::newDoubleArray("irradiance_front", 3, cells);
  const bool changed = !changes.radiance.empty();
  for (vtkIdType e = 0; e < cells; ++e)
  {
    const std::size_t i = c.cellElement[static_cast<std::size_t>(e)];
    const glm::dvec3 df = changed ? changes.radiance[2 * i] : glm::dvec3(0.0);
    const glm::dvec3 db = changed ? changes.radiance[2 * i + 1] : glm::dvec3(0.0);
    const glm::dvec3 de =
      changed ? changes.directIrradiance[2 * i] + changes.indirectIrradiance[2 * i] : glm::dvec3(0.0);
    vlf::setTuple3(irradiance, e, glm::max(vlf::tuple3(baseIrradiance, e) + de, glm::dvec3(0.0)));
    // The shadow rays of the change and of the build's direct light
    // differ: never darker than black.
    vlf::setTuple3(front, e, glm::max(vlf::tuple3(baseFront, e) + df, glm::dvec3(0.0)));
    vlf::setTuple3(back, e, glm::max(vlf::tuple3(baseBack, e) + db, glm::dvec3(0.0)));
    vlf::setTuple3(changeFront, e, df);
    vlf::setTuple3(changeBack, e, db);
  }
  output->GetCellData()->AddArray(front);
  output->GetCellData()->AddArray(back);
  output->GetCellData()->AddArray(changeFront);
  output->GetCellData()->AddArray(changeBack);
  output->GetCellData()->AddArray(irradiance);
  output->GetPointData()->AddArray(pointMean(base, front, c.elementArea, "radiance"));
  output->GetPointData()->SetActiveScalars("radiance");
  this->Last.shadowMs = millisecondsSince(start);

  vtkFieldData* fieldData = output->GetFieldData();
  fieldData->AddArray(oneValue("evaluated_sides", static_cast<double>(changes.evaluated)));
  fieldData->AddArray(oneValue("skipped_sides", static_cast<double>(changes.skipped)));
  fieldData->AddArray(oneValue("shading_ms", this->Last.shadingMs));
  fieldData->AddArray(oneValue("shadow_ms", this->Last.shadowMs));
}

// Port 2: the object's energy, the work done and, with a field mode, the
// coupled ledger; one row, channel sums.
void vtkLightFieldDynamicObject::FillEnergyOutput(vtkTable* output)
{
  const Cache& c = *this->State;
  const vlf::ObjectPlacement& placement = c.placement;
  const vlf::ElementChanges& changes = placement.changes;
  const vlf::ObjectEnergy energy =
    vlf::objectEnergy(*c.object, placement.lighting, *c.scene, c.field->elements, changes);
  // Without a field mode there is no coupled ledger nor solve: the columns
  // from "emitted" on are left out (and `update` is only a stand-in).
  const vlf::FieldUpdate none;
  const vlf::FieldUpdate& update = placement.update ? *placement.update : none;
  const vlf::CoupledLedger& ledger = update.ledger;
  // Grouped on lines by source: the object's energy, the work done and its
  // timings; then, only with a field mode, the coupled ledger, the solve and
  // its timings.
  const std::pair<const char*, Total> columns[] = {
    { "intercepted", energy.intercepted }, { "absorbed", energy.absorbed }, { "reemitted", energy.reemitted },
    { "static_received_change", energy.staticReceivedChange },
    { "static_absorbed_change", energy.staticAbsorbedChange }, { "closed_imbalance", energy.closedImbalance() },
    { "evaluated_sides", this->Last.evaluatedSides }, { "skipped_sides", this->Last.skippedSides },
    { "bounces", placement.lighting.bounces },
    { "shading_ms", this->Last.shadingMs }, { "shadow_ms", this->Last.shadowMs }, { "update_ms", this->Last.updateMs },
    { "emitted", ledger.emitted }, { "absorbed_by_scene", ledger.absorbedByScene },
    { "absorbed_by_object", ledger.absorbedByObject }, { "escaped", ledger.escaped }, { "unshot", ledger.unshot },
    { "quadrature", ledger.quadrature }, { "intercepted_by_object", ledger.interceptedByObject },
    { "imbalance", ledger.imbalance() },
    { "cut_rays", update.cutRays }, { "iterations", update.iterations }, { "residual", update.residual },
    { "cut_ms", this->Last.cutMs }, { "direct_ms", this->Last.directMs }, { "solve_ms", this->Last.solveMs },
  };
  constexpr std::size_t withoutFieldMode = 12;
  const std::size_t shown = placement.update ? std::size(columns) : withoutFieldMode;
  for (std::size_t i = 0; i < shown; ++i)
  {
    output->AddColumn(oneValue(columns[i].first, columns[i].second.value));
  }
}

std::string vtkLightFieldDynamicObject::PropertyOf(const std::string& parameter) const
{
  // The core's object transform is in degrees and spells colour the British way.
  if (parameter == "rotationDegrees")
  {
    return "Rotation";
  }
  if (parameter == "colour")
  {
    return "Color";
  }
  if (parameter == "object")
  {
    return "the object (input port 1)";
  }
  return this->Superclass::PropertyOf(parameter);
}

void vtkLightFieldDynamicObject::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ShadingMode: " << this->GetShadingModeAsString() << "\n";
  os << indent << "ShadowMode: " << this->GetShadowModeAsString() << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Rotation: " << this->Rotation[0] << " " << this->Rotation[1] << " " << this->Rotation[2] << "\n";
  os << indent << "Translation: " << this->Translation[0] << " " << this->Translation[1] << " "
     << this->Translation[2] << "\n";
  os << indent << "Transform: " << this->Transform << "\n";
  os << indent << "UseColor: " << (this->UseColor ? "on" : "off") << "\n";
  os << indent << "Color: " << this->Color[0] << " " << this->Color[1] << " " << this->Color[2] << "\n";
  os << indent << "DefaultReflectance: " << this->DefaultReflectance[0] << " " << this->DefaultReflectance[1] << " "
     << this->DefaultReflectance[2] << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "Subdivisions: " << this->Subdivisions << "\n";
  os << indent << "LastShadingTime: " << this->Last.shadingMs << " ms\n";
  os << indent << "LastShadowTime: " << this->Last.shadowMs << " ms\n";
  os << indent << "LastUpdateTime: " << this->Last.updateMs << " ms\n";
  os << indent << "LastCutTime: " << this->Last.cutMs << " ms\n";
  os << indent << "LastDirectTime: " << this->Last.directMs << " ms\n";
  os << indent << "LastSolveTime: " << this->Last.solveMs << " ms\n";
  os << indent << "LastIterations: " << this->Last.iterations << "\n";
  os << indent << "LastEvaluatedSides: " << this->Last.evaluatedSides << "\n";
  os << indent << "LastSkippedSides: " << this->Last.skippedSides << "\n";
  os << indent << "PlacementCount: " << this->PlacementCount << "\n";
}
