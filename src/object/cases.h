#pragma once
// Placements of the dynamic object with known difficulties, read from
// data/object-cases.json, for measuring what the object changes in the image
// against the path tracer (vlf bench and tests/analytic share them).
#include "object/dynamic_object.h"
#include "render/camera.h"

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

} // namespace vlf
