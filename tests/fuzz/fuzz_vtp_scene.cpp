// Fuzz target: the .vtp scene path, a VTK XML PolyData file written to
// scene.vtp and loaded as the vlf command loads a scene (cli::loadSceneFile:
// VTK's messages collected, an emitter required), and once more without an
// emitter required (readSceneFile, as vtkVLFSceneReader can). VTK's XML
// reader is Debian's, uninstrumented; vlf's conversion of its polydata
// (vtkVLFSceneConversion) is instrumented. InputError is the expected outcome
// for bad input; a scene that loads must satisfy scene_fuzz.h.
#include "fuzz_support.h"
#include "scene_fuzz.h"

#include "util/error.h"
#include "scene_vtk.h"
#include "vtkVLFSceneFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vlf;
  const std::filesystem::path path = fuzz::scratchFolder() / "scene.vtp";
  fuzz::writeFile(path, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    fuzz::checkScene(cli::loadSceneFile(path.string()), true);
  } catch (const InputError&) {
    // the expected outcome for bad input
  }
  try {
    fuzz::checkScene(readSceneFile(path, false), false);
  } catch (const InputError&) {
  }
  return 0;
}
