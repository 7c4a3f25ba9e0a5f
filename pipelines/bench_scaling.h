#pragma once
// vlf bench --scaling (issue 14): how the cost grows with the scene. For
// buildings of growing size from pipelines/make_building.py, at each preset:
// the build by phase, its peak memory and file size, the first view from the
// stored file (load, the object's set-up, its first move, render), a further
// view, a move of the object, and the view without the object against the
// path tracer (its ground truth kept in the output folder for the next run).
// Writes scaling.json, scaling.csv and three log-log plots (time, memory,
// error) to the output folder and, with --markdown, the table into that
// file's section "scaling PRESETS" (one per set of presets run).
#include "field/light_field.h"
#include "render/renderer.h"

#include <string>
#include <vector>

namespace vlf::cli {

struct BuildingSize {
  int rooms = 2, level = 4; // make_building.py's --rooms and --level
};

struct ScalingSettings {
  std::string output, markdown;
  std::vector<BuildingSize> sizes;
  std::vector<Quality> presets;
  int width = 256, height = 256;
  int referenceSpp = 256; // paths per pixel of the ground truths
  RenderOptions render;
};

// "2:4,2:6,4:6" (rooms:level); InputError naming --scaling-sizes otherwise.
std::vector<BuildingSize> parseBuildingSizes(const std::string& text);

void runScalingStudy(const ScalingSettings& settings);

} // namespace vlf::cli
