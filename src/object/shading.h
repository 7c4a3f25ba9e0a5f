#pragma once
// The light the dynamic object receives from the static scene, at its shading
// samples (dynamic_object.h), in one of three modes:
//
//   simple    Wither's simple shading: every emitter triangle a point light at
//             its centroid of intensity Le A cos(theta_emitter) (front only),
//             E = sum Le A cos_e cos_x / r^2. Direct light only, no shadows.
//   advanced  Wither's advanced shading: E = FieldGather::irradiance(x, n,
//             stride), the field's radiance gathered over the hemisphere and
//             normalised by the projected cell area, pi sum L cos Omega / sum
//             cos Omega. Static shadows and colour bleeding come from the
//             field; so does the direct light, as the field sees the emitters
//             (aliased over its few directions), and the object is blind to
//             itself: right for a convex object only.
//   full      Exact direct light from the emitters with the static scene and
//             the object itself as occluders (object_lights), plus the
//             field's indirect light gathered with the object in the way
//             (object_gather): directions whose ray from x meets the object
//             before the static source bring the object's own radiance, which
//             is iterated to convergence (interreflection). Right for a
//             concave object too; a convex one cannot see itself, and is
//             spared the rays.
//
// All modes: Lambertian, L = rho / pi E on each side the object shows.
#include "object/dynamic_object.h"
#include "geometry/elements.h"
#include "geometry/embree_scene.h"
#include "field/gather.h"
#include "field/light_field.h"
#include "object/gather.h"
#include "object/lights.h"
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <functional>
#include <string>
#include <vector>

namespace vlf {

// Field: the object's light from the field's own transport with the object
// in it (object/field_update.h); shade() does not compute it.
enum class ObjectShadingMode { Simple, Advanced, Full, Field };
// "simple", "advanced", "full" or "field"; ParameterError naming shadingMode otherwise.
ObjectShadingMode parseObjectShading(const std::string& name);
const char* toString(ObjectShadingMode mode);

struct ObjectShadingSettings {
  ObjectShadingMode mode = ObjectShadingMode::Field;
  int stride = 2;          // gather every stride-th direction (Wither's half the directions: 2)
  int lightSamples = 16;   // shadow rays per light and sample (full)
  int objectRays = 4;      // full: rays per direction measuring how much of it the object covers (object_gather)
  double tolerance = 1e-5; // interreflection: stop when no irradiance changes by more than this fraction of the largest
  int maxBounces = 200;
  // InputError naming the offending value.
  void validate() const;
};

// Per sample side 2 s + k (k = Front, Back; the back of a closed object stays 0).
struct ObjectLighting {
  ObjectShadingMode mode = ObjectShadingMode::Full;
  std::vector<glm::dvec3> irradiance;
  // The part straight from the emitters: all of it in simple, none kept apart
  // in advanced (the field carries it), the exact direct light in full.
  std::vector<glm::dvec3> directIrradiance;
  std::vector<glm::dvec3> radiance; // rho / pi * irradiance
  int bounces = 0;                  // interreflection iterations (full)

  // Radiance leaving the object at barycentric (u, v) of its triangle `triangle`, on `side`.
  glm::dvec3 radianceAt(const DynamicObject& object, std::uint32_t triangle, double u, double v, Side side) const;
  // The same with the samples' direct light replaced by `direct`, the direct
  // irradiance at that very point (full mode, where it is kept apart): the
  // point's own facet and shadows instead of the samples' smooth normals.
  glm::dvec3 radianceAt(const DynamicObject& object, std::uint32_t triangle, double u, double v, Side side,
                        const glm::dvec3& direct) const;
};

class ObjectShading {
public:
  // Keeps references to all three, which must outlive it. `staticEmbree` is
  // over `staticScene` alone.
  ObjectShading(const Scene& staticScene, const LightField& field, const EmbreeScene& staticEmbree);

  // The scene's response to the object: given the object's lighting, how
  // much the object changes the radiance each static element side sends out
  // (ElementChanges::radiance). With one, full shading is done twice, the
  // second time through the changed sides, so that the object sees its own
  // shadow on the scene rather than the field's lit surface; the second time
  // reuses the first's rays (the field's indirect light enters linearly).
  // shadeWithSceneResponse (object_shadows.h) supplies it; the other modes
  // ignore it.
  using SceneResponse = std::function<std::vector<glm::dvec3>(const ObjectLighting&)>;
  ObjectLighting shade(const DynamicObject& object, const ObjectShadingSettings& settings,
                       const SceneResponse& response = {}) const;

  // The static side, for what the object does to the scene (object_shadows).
  const Scene& staticScene() const { return scene_; }
  const LightField& field() const { return field_; }
  const EmbreeScene& staticEmbree() const { return embree_; }
  const ObjectGather& gather() const { return objectGather_; }
  const EmitterLights& lights() const { return lights_; }

  // The emitters' direct irradiance at point p of the object, whose side there
  // faces n: p is moved off the surface, and the object shadows itself unless
  // it is convex.
  glm::dvec3 directOnObject(const DynamicObject& object, const glm::dvec3& p, const glm::dvec3& n, int samples,
                            std::uint64_t seed) const;

private:
  ObjectLighting shadeSimple(const DynamicObject& object) const;
  ObjectLighting shadeAdvanced(const DynamicObject& object, const ObjectShadingSettings& settings) const;
  ObjectLighting shadeFull(const DynamicObject& object, const ObjectShadingSettings& settings,
                           const SceneResponse& response) const;

  struct PointLight {
    glm::dvec3 position, normal, intensity; // intensity along the normal: Le * area
  };
  const Scene& scene_;
  const LightField& field_;
  const EmbreeScene& embree_;
  FieldGather fieldGather_;
  ObjectGather objectGather_;
  EmitterLights lights_;
  std::vector<PointLight> pointLights_;
};

} // namespace vlf
