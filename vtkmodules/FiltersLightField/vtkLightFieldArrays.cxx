#include "vtkLightFieldArrays.h"

#include "vtkDoubleArray.h"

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
} // namespace vlf
