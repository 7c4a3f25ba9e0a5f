// Scenes and fields as vtkPolyData, and back.
//
// A scene in VTK is a vtkPolyData of triangles (polygons and strips are
// triangulated on the way in: polygons as fans) with two cell arrays of 3
// components: `reflectance` (the Lambertian albedo, each channel in [0, 1))
// and `emission` (emitted radiance of the front side, the side the polygon is
// counter-clockwise from; >= 0). polyDataFromScene also writes the material of
// each cell (`material`) and the materials (field data `material_name`,
// `material_reflectance`, `material_emission`), so that a scene survives the
// round trip exactly: same materials in the same order, and so the same
// Scene::hash that field files are tied to.
#ifndef vtkVLFSceneConversion_h
#define vtkVLFSceneConversion_h

#include "vlfFiltersLightFieldModule.h"
#include "vtkSmartPointer.h"

#include "geometry/obj_loader.h"
#include "geometry/scene.h"

#include <string>

class vtkPolyData;

namespace vlf
{
struct LightField;

/**
 * The scene a polydata describes. InputError naming `source` (a file name, or
 * the algorithm whose input it is) and the problem for: no triangles, a
 * missing `reflectance` array (or `emission`, when requireEmitter), an array
 * without 3 components or with another number of tuples than cells, a
 * reflectance outside [0, 1), a negative emission, a NaN or infinite value, a
 * cell that refers to a missing point; with requireEmitter, no emitting cell.
 * Degenerate triangles are dropped and counted in the report.
 */
VLFFILTERSLIGHTFIELD_EXPORT Scene sceneFromPolyData(
  vtkPolyData* polyData, const std::string& source, bool requireEmitter, LoadReport* report = nullptr);

/**
 * The scene as triangles, with the arrays sceneFromPolyData reads back.
 */
VLFFILTERSLIGHTFIELD_EXPORT vtkSmartPointer<vtkPolyData> polyDataFromScene(const Scene& scene);

/**
 * The field's surface elements, a cell each (a cluster of triangles: a
 * cell per triangle), with cell arrays `radiance_front`, `radiance_back`,
 * `irradiance_front` (3 components), `element_id` and `triangle_id` (the
 * scene triangle cut into it), and the
 * point array `radiance`: at each corner, the mean front radiance of the
 * elements around it weighted by their areas. Corners are shared only
 * between triangles of the same material and plane, so that colours are
 * smooth across a surface without bleeding over its edges.
 */
VLFFILTERSLIGHTFIELD_EXPORT vtkSmartPointer<vtkPolyData> elementMeshPolyData(
  const Scene& scene, const LightField& field);

} // namespace vlf

#endif
