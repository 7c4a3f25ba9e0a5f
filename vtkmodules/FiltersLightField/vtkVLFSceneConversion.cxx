#include "vtkVLFSceneConversion.h"
#include "vtkLightFieldArrays.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include "util/error.h"
#include "field/light_field.h"

#include <cmath>
#include <cstdint>
#include <array>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace vlf
{
namespace
{

std::string formatTriple(const glm::dvec3& v)
{
  std::ostringstream text;
  text << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return text.str();
}

bool isFinite(const glm::dvec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A cell array of 3 components and one tuple per cell; nullptr when absent
// and not required.
vtkDataArray* colourArray(vtkPolyData* polyData, const char* name, const char* meaning, bool required,
  const std::string& source)
{
  vtkDataArray* array = polyData->GetCellData()->GetArray(name);
  if (!array)
  {
    if (!required)
    {
      return nullptr;
    }
    throw InputError(source + ": no cell array '" + name + "' (" + meaning + ", 3 components per cell)");
  }
  if (array->GetNumberOfComponents() != 3)
  {
    throw InputError(source + ": cell array '" + name + "' has " +
      std::to_string(array->GetNumberOfComponents()) + " components, expected 3 (" + meaning + ")");
  }
  if (array->GetNumberOfTuples() != polyData->GetNumberOfCells())
  {
    throw InputError(source + ": cell array '" + name + "' has " + std::to_string(array->GetNumberOfTuples()) +
      " values for " + std::to_string(polyData->GetNumberOfCells()) + " cells");
  }
  return array;
}

// The materials polyDataFromScene stored, when present and consistent. Every
// one is kept in the scene, used by a cell or not, so all must be possible.
std::optional<std::vector<Material>> storedMaterials(vtkPolyData* polyData)
{
  vtkFieldData* fieldData = polyData->GetFieldData();
  vtkDataArray* reflectance = fieldData->GetArray("material_reflectance");
  vtkDataArray* emission = fieldData->GetArray("material_emission");
  auto* names = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("material_name"));
  if (!reflectance || !emission || reflectance->GetNumberOfComponents() != 3 ||
    emission->GetNumberOfComponents() != 3 || emission->GetNumberOfTuples() != reflectance->GetNumberOfTuples() ||
    (names && names->GetNumberOfValues() != reflectance->GetNumberOfTuples()))
  {
    return std::nullopt;
  }
  std::vector<Material> materials(static_cast<std::size_t>(reflectance->GetNumberOfTuples()));
  for (std::size_t m = 0; m < materials.size(); ++m)
  {
    const auto i = static_cast<vtkIdType>(m);
    materials[m].name = names ? names->GetValue(i) : "material " + std::to_string(m);
    materials[m].reflectance = tuple3(reflectance, i);
    materials[m].emission = tuple3(emission, i);
    if (materialProblem(materials[m]))
    {
      return std::nullopt;
    }
  }
  return materials;
}

// The points, each finite.
std::vector<glm::dvec3> positionsOf(vtkPolyData* polyData, const std::string& source)
{
  std::vector<glm::dvec3> positions(static_cast<std::size_t>(polyData->GetNumberOfPoints()));
  for (std::size_t i = 0; i < positions.size(); ++i)
  {
    double p[3];
    polyData->GetPoint(static_cast<vtkIdType>(i), p);
    positions[i] = { p[0], p[1], p[2] };
    if (!isFinite(positions[i]))
    {
      throw InputError(source + ": point " + std::to_string(i) + " " + formatTriple(positions[i]) + " is not finite");
    }
  }
  return positions;
}

// The polygons fan-triangulated and the strips cut into triangles, with the
// cell each triangle comes from (for its material).
class Triangulation
{
public:
  Triangulation(vtkPolyData* polyData, const std::string& source)
    : source_(source)
    , points_(polyData->GetNumberOfPoints())
  {
    const vtkIdType firstPolygon = polyData->GetNumberOfVerts() + polyData->GetNumberOfLines();
    this->AddPolygons(polyData->GetPolys(), firstPolygon);
    this->AddStrips(polyData->GetStrips(), firstPolygon + polyData->GetNumberOfPolys());
  }

  std::vector<glm::uvec3> triangles;
  std::vector<vtkIdType> cell;

private:
  void AddPolygons(vtkCellArray* polygons, vtkIdType firstCell)
  {
    this->ForEachCell(polygons, firstCell,
      [&](vtkIdType id, vtkIdType size, const vtkIdType* ids)
      {
        if (size < 3)
        {
          throw InputError(source_ + ": cell " + std::to_string(id) + " is a polygon of " + std::to_string(size) +
            " points (at least 3 are needed)");
        }
        for (vtkIdType k = 1; k + 1 < size; ++k)
        {
          this->Add(id, ids[0], ids[k], ids[k + 1]);
        }
      });
  }

  void AddStrips(vtkCellArray* strips, vtkIdType firstCell)
  {
    this->ForEachCell(strips, firstCell,
      [&](vtkIdType id, vtkIdType size, const vtkIdType* ids)
      {
        // Every other triangle of a strip is wound the other way round.
        for (vtkIdType k = 0; k + 2 < size; ++k)
        {
          if (k % 2 == 0)
          {
            this->Add(id, ids[k], ids[k + 1], ids[k + 2]);
          }
          else
          {
            this->Add(id, ids[k + 1], ids[k], ids[k + 2]);
          }
        }
      });
  }

  // Calls add(id, size, ids) for each cell of `cells`, numbered from
  // firstCell in the polydata's cell order, after checking its points.
  template <typename Add>
  void ForEachCell(vtkCellArray* cells, vtkIdType firstCell, Add&& add)
  {
    auto at = vtk::TakeSmartPointer(cells->NewIterator());
    for (at->GoToFirstCell(); !at->IsDoneWithTraversal(); at->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      at->GetCurrentCell(size, ids);
      const vtkIdType id = firstCell + at->GetCurrentCellId();
      this->CheckPoints(id, size, ids);
      add(id, size, ids);
    }
  }

  void CheckPoints(vtkIdType id, vtkIdType size, const vtkIdType* ids) const
  {
    for (vtkIdType k = 0; k < size; ++k)
    {
      if (ids[k] < 0 || ids[k] >= points_)
      {
        throw InputError(source_ + ": cell " + std::to_string(id) + " refers to point " + std::to_string(ids[k]) +
          ", but there are " + std::to_string(points_) + " points");
      }
    }
  }

  void Add(vtkIdType id, vtkIdType a, vtkIdType b, vtkIdType c)
  {
    triangles.push_back(
      { static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c) });
    cell.push_back(id);
  }

  const std::string& source_;
  vtkIdType points_;
};

// The colours of the cells that became triangles, each valid.
std::vector<Material> cellMaterials(vtkPolyData* polyData, const std::vector<vtkIdType>& triangleCell,
  vtkDataArray* reflectance, vtkDataArray* emission, const std::string& source)
{
  std::vector<Material> materials(static_cast<std::size_t>(polyData->GetNumberOfCells()));
  for (const vtkIdType cell : triangleCell)
  {
    Material& m = materials[static_cast<std::size_t>(cell)];
    m.reflectance = tuple3(reflectance, cell);
    m.emission = emission ? tuple3(emission, cell) : glm::dvec3(0.0);
    if (const std::optional<std::string> problem = materialProblem(m))
    {
      throw InputError(source + ": cell " + std::to_string(cell) + ": " + *problem);
    }
  }
  return materials;
}

// The stored materials (their order and names) when every cell agrees with
// its own; otherwise one material per distinct pair of colours.
void assignMaterials(Scene& scene, vtkPolyData* polyData, const std::vector<vtkIdType>& triangleCell,
  const std::vector<Material>& cellMaterial)
{
  auto* materialIds = vtkIntArray::SafeDownCast(polyData->GetCellData()->GetArray("material"));
  std::optional<std::vector<Material>> stored = storedMaterials(polyData);
  bool useStored = stored && materialIds && materialIds->GetNumberOfComponents() == 1 &&
    materialIds->GetNumberOfTuples() == polyData->GetNumberOfCells();
  for (std::size_t t = 0; useStored && t < triangleCell.size(); ++t)
  {
    const int id = materialIds->GetValue(triangleCell[t]);
    const Material& m = cellMaterial[static_cast<std::size_t>(triangleCell[t])];
    useStored = id >= 0 && static_cast<std::size_t>(id) < stored->size() &&
      (*stored)[static_cast<std::size_t>(id)].reflectance == m.reflectance &&
      (*stored)[static_cast<std::size_t>(id)].emission == m.emission;
  }
  scene.triangleMaterial.resize(triangleCell.size());
  if (useStored)
  {
    scene.materials = std::move(*stored);
    for (std::size_t t = 0; t < triangleCell.size(); ++t)
    {
      scene.triangleMaterial[t] = static_cast<std::uint32_t>(materialIds->GetValue(triangleCell[t]));
    }
    return;
  }
  std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, std::uint32_t> materialOf;
  for (std::size_t t = 0; t < triangleCell.size(); ++t)
  {
    const Material& m = cellMaterial[static_cast<std::size_t>(triangleCell[t])];
    const auto key = std::make_pair(std::array<double, 3>{ m.reflectance.x, m.reflectance.y, m.reflectance.z },
      std::array<double, 3>{ m.emission.x, m.emission.y, m.emission.z });
    auto [entry, added] = materialOf.try_emplace(key, static_cast<std::uint32_t>(scene.materials.size()));
    if (added)
    {
      scene.materials.push_back(m);
      scene.materials.back().name = "material " + std::to_string(entry->second);
    }
    scene.triangleMaterial[t] = entry->second;
  }
}

} // namespace

Scene sceneFromPolyData(vtkPolyData* polyData, const std::string& source, bool requireEmitter, LoadReport* report)
{
  if (!polyData)
  {
    throw InputError(source + ": no polygon data");
  }
  if (polyData->GetNumberOfPolys() + polyData->GetNumberOfStrips() == 0)
  {
    throw InputError(source + ": no triangles (" + std::to_string(polyData->GetNumberOfPoints()) + " points, " +
      std::to_string(polyData->GetNumberOfCells()) + " cells, none of them polygons or strips)");
  }
  vtkDataArray* reflectance = colourArray(polyData, "reflectance", "the diffuse albedo", true, source);
  vtkDataArray* emission =
    colourArray(polyData, "emission", "the emitted radiance of the front side", requireEmitter, source);

  Scene scene;
  scene.positions = positionsOf(polyData, source);
  Triangulation triangulation(polyData, source);
  scene.triangles = std::move(triangulation.triangles);
  assignMaterials(
    scene, polyData, triangulation.cell, cellMaterials(polyData, triangulation.cell, reflectance, emission, source));

  const std::size_t dropped = dropDegenerateTriangles(scene, source);
  const vtkIdType ignored = polyData->GetNumberOfVerts() + polyData->GetNumberOfLines();
  if (report)
  {
    report->droppedDegenerate = dropped;
    if (dropped > 0)
    {
      report->warnings.push_back(source + ": dropped " + std::to_string(dropped) +
        " degenerate (zero-area) triangles");
    }
    if (ignored > 0)
    {
      report->warnings.push_back(source + ": ignored " + std::to_string(ignored) +
        " vertex and line cells (only polygons and strips are surfaces)");
    }
  }
  if (requireEmitter && !scene.hasEmitter())
  {
    throw InputError(source + ": no emitter: no cell has an 'emission' above 0");
  }
  return scene;
}

vtkSmartPointer<vtkPolyData> polyDataFromScene(const Scene& scene)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(scene.positions.size()));
  for (std::size_t i = 0; i < scene.positions.size(); ++i)
  {
    const glm::dvec3& p = scene.positions[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  const auto triangleCount = static_cast<vtkIdType>(scene.triangleCount());
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  triangles->AllocateExact(triangleCount, 3 * triangleCount);
  auto reflectance = newDoubleArray("reflectance", 3, triangleCount);
  auto emission = newDoubleArray("emission", 3, triangleCount);
  auto material = vtkSmartPointer<vtkIntArray>::New();
  material->SetName("material");
  material->SetNumberOfTuples(triangleCount);
  for (std::size_t t = 0; t < scene.triangleCount(); ++t)
  {
    const vtkIdType ids[3] = { scene.triangles[t][0], scene.triangles[t][1], scene.triangles[t][2] };
    triangles->InsertNextCell(3, ids);
    const auto cell = static_cast<vtkIdType>(t);
    setTuple3(reflectance, cell, scene.material(t).reflectance);
    setTuple3(emission, cell, scene.material(t).emission);
    material->SetValue(cell, static_cast<int>(scene.triangleMaterial[t]));
  }

  const auto materialCount = static_cast<vtkIdType>(scene.materials.size());
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("material_name");
  names->SetNumberOfValues(materialCount);
  auto materialReflectance = newDoubleArray("material_reflectance", 3, materialCount);
  auto materialEmission = newDoubleArray("material_emission", 3, materialCount);
  for (vtkIdType m = 0; m < materialCount; ++m)
  {
    const Material& material_ = scene.materials[static_cast<std::size_t>(m)];
    names->SetValue(m, material_.name);
    setTuple3(materialReflectance, m, material_.reflectance);
    setTuple3(materialEmission, m, material_.emission);
  }

  return newTriangleMesh(
    points, triangles, { reflectance, emission, material }, { names, materialReflectance, materialEmission });
}

namespace
{

// Element corners are merged when they coincide within this fraction of the
// scene's bounding radius and lie on triangles of one material and plane.
constexpr double mergeTolerance = 1e-9;

struct CornerKey
{
  std::int64_t x, y, z;
  std::uint32_t surface;
  bool operator==(const CornerKey&) const = default;
};

struct CornerKeyHash
{
  std::size_t operator()(const CornerKey& k) const
  {
    std::size_t h = std::hash<std::int64_t>()(k.x);
    for (const std::size_t part : { std::hash<std::int64_t>()(k.y), std::hash<std::int64_t>()(k.z),
           std::hash<std::uint32_t>()(k.surface) })
    {
      h ^= part + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};

} // namespace

vtkSmartPointer<vtkPolyData> elementMeshPolyData(const Scene& scene, const LightField& field)
{
  const ElementMesh& elements = field.elements;
  // A cell per element, but one per triangle of a cluster.
  const auto elementCount =
    static_cast<vtkIdType>(elements.size() + elements.clusteredTriangles() - elements.clusters());
  const double quantum = std::max(scene.bounds().radius(), 1e-300) * mergeTolerance;
  const std::vector<std::uint32_t> surface = planarSurfaces(scene);

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  std::unordered_map<CornerKey, vtkIdType, CornerKeyHash> cornerPoint;
  std::vector<glm::dvec3> weightedRadiance;
  std::vector<double> weight;

  auto polygons = vtkSmartPointer<vtkCellArray>::New();
  polygons->AllocateEstimate(elementCount, 3);
  auto radianceFront = newDoubleArray("radiance_front", 3, elementCount);
  auto radianceBack = newDoubleArray("radiance_back", 3, elementCount);
  auto irradianceFront = newDoubleArray("irradiance_front", 3, elementCount);
  auto elementId = vtkSmartPointer<vtkIdTypeArray>::New();
  elementId->SetName("element_id");
  elementId->SetNumberOfTuples(elementCount);
  auto triangleId = vtkSmartPointer<vtkIdTypeArray>::New();
  triangleId->SetName("triangle_id");
  triangleId->SetNumberOfTuples(elementCount);

  vtkIdType cell = 0;
  for (std::uint32_t element = 0; element < elements.size(); ++element)
  {
    const glm::dvec3& front = field.radiance(element, Front);
    for (const std::uint32_t triangle : elements.triangles(element))
    {
      // A lattice triangle, the polygon of a cell cut along a contact, or a
      // cluster's triangle.
      const std::vector<glm::dvec3> corners = elements.clustered(element)
        ? std::vector<glm::dvec3>{ scene.vertex(triangle, 0), scene.vertex(triangle, 1), scene.vertex(triangle, 2) }
        : elements.corners(scene, element);
      const double area = elements.areaIn(scene, element, triangle);
      std::array<vtkIdType, ElementOutline::capacity> ids;
      for (std::size_t c = 0; c < corners.size(); ++c)
      {
        const glm::dvec3& p = corners[c];
        const CornerKey key{ std::llround(p.x / quantum), std::llround(p.y / quantum),
          std::llround(p.z / quantum), surface[triangle] };
        auto [entry, added] = cornerPoint.try_emplace(key, points->GetNumberOfPoints());
        if (added)
        {
          points->InsertNextPoint(p.x, p.y, p.z);
          weightedRadiance.emplace_back(0.0);
          weight.push_back(0.0);
        }
        ids[c] = entry->second;
        weightedRadiance[static_cast<std::size_t>(ids[c])] += area * front;
        weight[static_cast<std::size_t>(ids[c])] += area;
      }
      polygons->InsertNextCell(static_cast<vtkIdType>(corners.size()), ids.data());
      setTuple3(radianceFront, cell, front);
      setTuple3(radianceBack, cell, field.radiance(element, Back));
      setTuple3(irradianceFront, cell, field.solution.irradiance[sideIndex(element, Front)]);
      elementId->SetValue(cell, element);
      triangleId->SetValue(cell, triangle);
      ++cell;
    }
  }

  auto radiance = newDoubleArray("radiance", 3, points->GetNumberOfPoints());
  for (std::size_t i = 0; i < weight.size(); ++i)
  {
    setTuple3(radiance, static_cast<vtkIdType>(i),
      weight[i] > 0.0 ? weightedRadiance[i] / weight[i] : glm::dvec3(0.0));
  }

  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polygons);
  mesh->GetCellData()->AddArray(radianceFront);
  mesh->GetCellData()->AddArray(radianceBack);
  mesh->GetCellData()->AddArray(irradianceFront);
  mesh->GetCellData()->AddArray(elementId);
  mesh->GetCellData()->AddArray(triangleId);
  mesh->GetPointData()->AddArray(radiance);
  mesh->GetPointData()->SetActiveScalars("radiance");
  return mesh;
}

} // namespace vlf
