#pragma once
// Placements of the dynamic object with known difficulties, read from
// data/object-cases.json, for measuring what the object changes in the image
// against the path tracer (vlf bench and tests/analytic share them).
#include "field/light_field.h"
#include "geometry/scene.h"
#include "object/dynamic_object.h"
#include "render/camera.h"
#include "render/image_metrics.h"
#include "render/path_tracer.h"
#include "render/renderer.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vlf {

struct ObjectCase {
  std::string name, description;
  std::filesystem::path scene; // absolute, from the data folder
  Camera camera;               // of the requested size
  std::string shape;           // a built-in shape (geometry/shapes.h)
  ObjectTransform transform;
  std::optional<glm::dvec3> colour;

  DynamicObject object() const;
};

// InputError naming the file and the entry for anything malformed.
std::vector<ObjectCase> loadObjectCases(const std::filesystem::path& file, int width, int height);

// A case made ready to measure, the same for vlf bench and tests/analytic:
// its scene, the field built quietly at the default preset, its object, the
// render options of every image measured (16 samples per pixel, quiet) and
// the image without the object.
struct PreparedCase {
  explicit PreparedCase(const ObjectCase& c);

  // The change an image with the object shows against `without`, measured
  // against the references' change (deltaError).
  DeltaError delta(const ReferenceImage& truthWith, const ReferenceImage& truthWithout, const Image& with) const;

  Scene scene;
  LightField field;
  DynamicObject object;
  RenderOptions options;
  Image without;
};

} // namespace vlf
