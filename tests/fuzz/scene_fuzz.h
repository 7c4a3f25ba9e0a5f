#pragma once
// What the scene targets (obj_loader, vtp_scene) check of a scene that loaded:
// what scene.h and the loaders promise.
#include "fuzz_support.h"

#include "geometry/scene.h"

#include <cmath>

namespace vlf::fuzz {

inline bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

inline void checkScene(const Scene& scene, bool requireEmitter) {
  if (scene.triangles.empty()) broken("a scene without triangles loaded");
  if (scene.triangleMaterial.size() != scene.triangles.size()) broken("not one material per triangle");
  for (const glm::dvec3& p : scene.positions)
    if (!finite(p)) broken("a non-finite vertex position loaded");
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    for (int corner = 0; corner < 3; ++corner)
      if (scene.triangles[t][corner] >= scene.positions.size()) broken("a triangle refers to a missing vertex");
    if (scene.triangleMaterial[t] >= scene.materials.size()) broken("a triangle refers to a missing material");
    if (!(scene.area(t) > 0.0) || !finite(scene.normal(t))) broken("a degenerate triangle was not dropped");
  }
  for (const Material& m : scene.materials) {
    for (int c = 0; c < 3; ++c) {
      if (!(m.reflectance[c] >= 0.0 && m.reflectance[c] < 1.0)) broken("a reflectance outside [0, 1) loaded");
      if (!(m.emission[c] >= 0.0) || !std::isfinite(m.emission[c])) broken("a negative or non-finite emission loaded");
    }
  }
  if (requireEmitter && !scene.hasEmitter()) broken("a static scene without an emitter loaded");
  (void)scene.hash();
  (void)scene.bounds();
}

} // namespace vlf::fuzz
