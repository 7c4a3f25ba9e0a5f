#pragma once
// OBJ + MTL input through tinyobjloader, validated: every problem is an
// InputError naming the file, the line or element, and the problem.
#include "geometry/scene.h"

#include <filesystem>
#include <string>
#include <vector>

namespace vlf {

struct LoadReport {
  std::size_t droppedDegenerate = 0;
  std::vector<std::string> warnings;
};

// Kd is the reflectance, Ke the emitted radiance; polygons are fan-triangulated.
// A static scene (requireEmitter) must have an emitter, and every face must
// have a material: a forgotten usemtl would otherwise go unnoticed. A dynamic
// object need not emit, and faces without usemtl get a grey 0.8 "default"
// material (with a warning), since meshes for objects often come without MTL.
// Degenerate triangles are dropped and counted in the report. Unless quiet,
// the reading shows progress (util/progress.h).
Scene loadObj(const std::filesystem::path& path, bool requireEmitter, LoadReport* report = nullptr, bool quiet = true);

} // namespace vlf
