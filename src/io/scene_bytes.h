#pragma once
// A scene and its load report as bytes, for a scene read in another process
// (the .vtp reader's helper, vtkVLFSceneFile.cxx) to come back through a pipe.
#include "geometry/obj_loader.h"
#include "geometry/scene.h"

#include <string>
#include <string_view>

namespace vlf {

std::string sceneToBytes(const Scene& scene, const LoadReport& report);

// The scene sceneToBytes wrote; std::runtime_error when `bytes` is cut short
// or has bytes left over.
Scene sceneFromBytes(std::string_view bytes, LoadReport* report = nullptr);

} // namespace vlf
