#include "vtkLightFieldArrays.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"

namespace vlf
{
vtkSmartPointer<vtkDoubleArray> newDoubleArray(const char* name, int components, vtkIdType tuples)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

glm::dvec3 tuple3(vtkDataArray* array, vtkIdType i)
{
  double value[3];
  array->GetTuple(i, value);
  return { value[0], value[1], value[2] };
}

void setTuple3(vtkDoubleArray* array, vtkIdType i, const glm::dvec3& v)
{
  const double value[3] = { v.x, v.y, v.z };
  array->SetTypedTuple(i, value);
}

vtkSmartPointer<vtkPolyData> newTriangleMesh(vtkPoints* points, vtkCellArray* triangles,
  std::initializer_list<vtkAbstractArray*> cellArrays, std::initializer_list<vtkAbstractArray*> fieldArrays)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(triangles);
  for (vtkAbstractArray* array : cellArrays)
  {
    mesh->GetCellData()->AddArray(array);
  }
  for (vtkAbstractArray* array : fieldArrays)
  {
    mesh->GetFieldData()->AddArray(array);
  }
  return mesh;
}
} // namespace vlf
