// Fuzz target: vlf::loadObj on an OBJ file and, optionally, its MTL file.
//
// The input is the OBJ text, optionally followed by the separator line
// "#@mtl" and the MTL text: the OBJ part is written to scene.obj and the MTL
// part (when there is one) to scene.mtl beside it, so an OBJ that says
// `mtllib scene.mtl` has its materials fuzzed too. Without a separator no
// scene.mtl exists, so every input stands on its own.
//
// Each input is loaded as a static scene (an emitter and a material on every
// face required) and as a dynamic object (neither required). InputError is
// the expected outcome for bad input; a scene that loads must satisfy what
// obj_loader.h and scene.h promise (scene_fuzz.h).
#include "fuzz_support.h"
#include "scene_fuzz.h"

#include "util/error.h"
#include "geometry/obj_loader.h"

namespace {

using namespace vlf;

constexpr std::string_view kMtlSeparator = "#@mtl\n";

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t separator = input.find(kMtlSeparator);
  const std::filesystem::path obj = fuzz::scratchFolder() / "scene.obj";
  const std::filesystem::path mtl = fuzz::scratchFolder() / "scene.mtl";
  fuzz::writeFile(obj, input.substr(0, separator));
  if (separator != std::string_view::npos) {
    fuzz::writeFile(mtl, input.substr(separator + kMtlSeparator.size()));
  } else {
    std::error_code ignored;
    std::filesystem::remove(mtl, ignored);
  }
  for (const bool requireEmitter : {true, false}) {
    try {
      LoadReport report;
      const Scene scene = loadObj(obj, requireEmitter, &report);
      fuzz::checkScene(scene, requireEmitter);
    } catch (const InputError&) {
      // the expected outcome for bad input
    }
  }
  return 0;
}
