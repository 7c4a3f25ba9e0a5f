#pragma once
// What the dynamic object does to the static scene: the change of the light
// static surface points receive, per rendered point and per element, in one of
// four modes:
//
//   none  nothing.
//   hard  for each light (object_lights), a shadow test from the point to
//         the light's centre: where the object blocks that segment, the
//         light's direct contribution is removed. The segment is traced
//         against the static scene first and the object's own Embree scene
//         second, and ends at the point and at the light's centre, so the
//         artefacts of Wither's shadow maps cannot arise: a point a static
//         occluder already shadows keeps its radiance (no piercing through
//         static geometry), and nothing behind the light's plane is shadowed
//         (no reverse projection).
//   soft  the lights area-sampled with the object as an extra occluder, by
//         the same shadow rays with and without it: umbra and penumbra as
//         geometry makes them, the difference low in noise.
//   full  soft, plus the indirect light: over the directions whose ray from
//         the point towards the source meets the object before the static
//         source, the object's outgoing radiance replaces the field's,
//             Delta E = pi sum (L_object - L_field) cos Omega / sum cos Omega,
//         the hemisphere normalisation of the gather (object_gather). So the
//         object blocks the field's light and adds what it reflects.
//
// The static field itself is not updated (vlf-method.md, Wither's energy
// balance): these are first-order changes, the light the object takes or
// gives once, not what the static surfaces then pass on.
#include "object/dynamic_object.h"
#include "render/field_shading.h"
#include "object/lights.h"
#include "object/shading.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace vlf {

// Field: the object in the field's own transport (object/field_update.h);
// its direct part here is soft's, and its element changes come from there.
enum class ObjectShadowMode { None, Hard, Soft, Full, Field };
// "none", "hard", "soft", "full" or "field"; ParameterError naming shadowMode otherwise.
ObjectShadowMode parseObjectShadows(const std::string& name);
const char* toString(ObjectShadowMode mode);

struct ObjectShadowSettings {
  // Field by default: every bounce between the object and the scene
  // (docs/BENCHMARKS.md has its accuracy and cost against the other modes).
  ObjectShadowMode mode = ObjectShadowMode::Field;
  int lightSamples = 16; // shadow rays per light and point (per element: shared out over 4 points)
  int stride = 2;        // full: gather every stride-th direction
  int objectRays = 4;    // full: rays per direction measuring how much of it the object covers (object_gather)
  void validate() const;
};

// Per element side 2 e + k: the changes of irradiance and the radiance change
// they make, rho / pi (direct + indirect).
struct ElementChanges {
  std::vector<glm::dvec3> directIrradiance, indirectIrradiance, radiance;
  std::size_t evaluated = 0; // element sides within the object's reach
  std::size_t skipped = 0;   // the others, left unchanged
};

class ObjectInfluence {
public:
  // One placement of the object: keeps references to all four, which must
  // outlive it. `lighting` is the object's (full mode reads its radiance).
  ObjectInfluence(const ObjectShading& statics, const DynamicObject& object, const ObjectLighting& lighting,
                  const ObjectShadowSettings& settings);

  ObjectShadowMode mode() const { return settings_.mode; }
  const ObjectShading& statics() const { return statics_; }

  // Direct irradiance at static point x on the side of unit normal n, without
  // the object and with its shadow as the mode casts it; the same shadow rays
  // for both. Deterministic in seed.
  EmitterLights::Direct directIrradiance(const glm::dvec3& x, const glm::dvec3& n, std::uint64_t seed) const;
  // The same with `samples` shadow rays per light instead of the settings'.
  EmitterLights::Direct directIrradiance(const glm::dvec3& x, const glm::dvec3& n, int samples,
                                         std::uint64_t seed) const;
  glm::dvec3 directChange(const glm::dvec3& x, const glm::dvec3& n, std::uint64_t seed) const;
  // withObject - withoutObject with `samples` rays, traced only where the object blocks (soft, full, field).
  glm::dvec3 directChange(const glm::dvec3& x, const glm::dvec3& n, int samples, std::uint64_t seed) const;
  // Full only (zero otherwise): the change of the indirect irradiance.
  glm::dvec3 indirectChange(const glm::dvec3& x, const glm::dvec3& n) const;
  // rho / pi (direct + indirect change) at a point of the static scene, on the side facing toEye.
  glm::dvec3 radianceChange(const SurfacePoint& point, const glm::dvec3& toEye, std::uint64_t seed) const;

  // Whether the object can block some light's direct light at x, or stands
  // above x's horizon (for the indirect change): outside both, nothing changes.
  // `slack` widens the test to every point within that distance of x.
  bool mayShadow(const glm::dvec3& x, double slack = 0.0) const;
  bool aboveHorizon(const glm::dvec3& x, const glm::dvec3& n) const;

  // Every element side: direct change averaged over four points of the
  // element (those of the build's direct light), indirect change at its
  // centroid. Sides out of reach are skipped (and counted).
  ElementChanges elementChanges() const;

private:
  const ObjectShading& statics_;
  const DynamicObject& object_;
  const ObjectLighting& lighting_;
  ObjectShadowSettings settings_;
};

// The object's light with the scene's response folded back once (full
// shading): the object is shaded, its influence on the scene worked out, and
// the object shaded again seeing the changed scene (ObjectShading::shade's
// SceneResponse), so that its underside gathers its own shadow on the floor,
// not the field's lit floor. Other shading modes, or no shadows: shade().
ObjectLighting shadeWithSceneResponse(const ObjectShading& statics, const DynamicObject& object,
                                      const ObjectShadingSettings& shading, const ObjectShadowSettings& shadows);

} // namespace vlf
