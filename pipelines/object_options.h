#pragma once
// The dynamic object's options, for the commands that place one in a field:
// --object FILE|cube|sphere and how it is placed, coloured, shaded and
// shadowed (src/dynamic_object.h, object_shading.h, object_shadows.h).
#include "object/dynamic_object.h"
#include "object/shading.h"
#include "object/shadows.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace vlf::cli {

struct ObjectOptions {
  std::string object; // an OBJ file, or the built-in "cube" or "sphere"; empty: no object
  double scale = 1.0;
  std::optional<std::string> rotate, translate, colour; // "x,y,z"
  double sampleSpacing = 0.25;
  std::string shading = "field", shadows = "field"; // the defaults: see ObjectShadowSettings

  // The placement and look options need --object. withModes: also
  // --object-shading and --object-shadows, the field's approximations (the
  // reference path tracer has none).
  void add(CLI::App& command, bool withModes = true);
  // Nothing without --object. InputError naming the option for a bad value
  // (warnings from loading the mesh go to stderr).
  std::optional<DynamicObject> resolve() const;
  ObjectShadingSettings shadingSettings() const;
  ObjectShadowSettings shadowSettings() const;
};

} // namespace vlf::cli
