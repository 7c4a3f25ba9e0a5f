// Scene files: OBJ with its MTL, or VTK XML PolyData (.vtp) with the cell
// arrays of vtkVLFSceneConversion.h.
#ifndef vtkVLFSceneFile_h
#define vtkVLFSceneFile_h

#include "vlfIOLightFieldModule.h"

#include "geometry/obj_loader.h"
#include "geometry/scene.h"

#include <filesystem>

namespace vlf
{

/**
 * The scene in `path`: a .vtp file (any case) through vtkXMLPolyDataReader
 * and sceneFromPolyData in the helper process vlf-read-vtp (found in
 * libexec/ beside the folder of the library or executable holding this
 * code), anything else through loadObj. InputError naming the file and the
 * problem when it is missing, unreadable, not a scene, crashes the reader,
 * or (requireEmitter) has no emitter; std::runtime_error naming the helper
 * when it cannot be run. Unless quiet, an OBJ file's reading shows progress.
 */
VLFIOLIGHTFIELD_EXPORT Scene readSceneFile(
  const std::filesystem::path& path, bool requireEmitter, LoadReport* report = nullptr, bool quiet = true);

} // namespace vlf

#endif
