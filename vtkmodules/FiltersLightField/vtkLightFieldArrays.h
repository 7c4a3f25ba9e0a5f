// The arrays the light-field filters write and read: vtkDoubleArray of
// colours and vectors as glm vectors. One copy for every filter.
#ifndef vtkLightFieldArrays_h
#define vtkLightFieldArrays_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <glm/glm.hpp>

#include <initializer_list>

class vtkAbstractArray;
class vtkCellArray;
class vtkDataArray;
class vtkDoubleArray;
class vtkPoints;
class vtkPolyData;

namespace vlf
{
/**
 * A named array of `tuples` tuples of `components` doubles, uninitialised.
 */
VLFFILTERSLIGHTFIELD_EXPORT vtkSmartPointer<vtkDoubleArray> newDoubleArray(
  const char* name, int components, vtkIdType tuples);

/**
 * Tuple i of a 3-component array, read and written as a vector.
 */
VLFFILTERSLIGHTFIELD_EXPORT glm::dvec3 tuple3(vtkDataArray* array, vtkIdType i);
VLFFILTERSLIGHTFIELD_EXPORT void setTuple3(vtkDoubleArray* array, vtkIdType i, const glm::dvec3& v);

/**
 * A polydata of these points and triangles, with these arrays per cell and
 * for the whole (its field data).
 */
VLFFILTERSLIGHTFIELD_EXPORT vtkSmartPointer<vtkPolyData> newTriangleMesh(vtkPoints* points, vtkCellArray* triangles,
  std::initializer_list<vtkAbstractArray*> cellArrays, std::initializer_list<vtkAbstractArray*> fieldArrays = {});
} // namespace vlf

#endif
