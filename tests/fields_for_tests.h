#pragma once
// Small light fields for the tests, and the object's machinery over them:
// the set-up the field, render and object tests share.
#include "field/light_field.h"
#include "geometry/embree_scene.h"
#include "object/dynamic_object.h"
#include "object/field_update.h"
#include "object/shading.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <memory>
#include <utility>

namespace vlf::fields {

// A small field's parameters; the others (direct light apart, iterations) at
// their defaults.
inline FieldParameters parameters(std::size_t directions, int resolution, double elementSize,
                                  double tolerance = 1e-5) {
  FieldParameters p;
  p.directions = directions;
  p.resolution = resolution;
  p.elementSize = elementSize;
  p.tolerance = tolerance;
  return p;
}

// No progress bar on the test's output.
inline BuildOptions quiet() {
  BuildOptions o;
  o.quiet = true;
  return o;
}

inline LightField build(const Scene& scene, const FieldParameters& p) { return buildLightField(scene, p, quiet()); }

// An object's placement: centred at `position`, scaled by `scale`.
inline ObjectTransform at(const glm::dvec3& position, double scale = 1.0) {
  ObjectTransform t;
  t.translation = position;
  t.scale = scale;
  return t;
}

// A static scene with its field and the object-side machinery over it: its
// Embree scene, the object's shading and the field coupling. Held by
// pointer because each keeps references to what comes before it.
struct Statics {
  Scene scene;
  LightField field;
  std::unique_ptr<EmbreeScene> embree;
  std::unique_ptr<ObjectShading> shading;
  std::unique_ptr<FieldCoupling> coupling;

  Statics(Scene s, const FieldParameters& p)
      : scene(std::move(s)), field(build(scene, p)), embree(std::make_unique<EmbreeScene>(scene)),
        shading(std::make_unique<ObjectShading>(scene, field, *embree)),
        coupling(std::make_unique<FieldCoupling>(*shading)) {}
};

} // namespace vlf::fields
