#pragma once
// The static scene's emitters as lights for the dynamic object: its lamps
// (joinLamps: a quad lamp is one light with one centre, not two triangles), and
// their direct light with the static scene and, optionally, the object as
// occluders, estimated with the same shadow rays so that the object's part
// (the difference) carries little noise.
#include "object/dynamic_object.h"
#include "geometry/embree_scene.h"
#include "field/emitters.h"
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace vlf {

class EmitterLights {
public:
  explicit EmitterLights(const Scene& staticScene);

  std::size_t size() const { return lights_.size(); }
  const glm::dvec3& centre(std::size_t light) const { return lights_[light].centre; } // of area
  double radius(std::size_t light) const { return lights_[light].radius; } // bounding sphere about the centre
  const glm::dvec3& emission(std::size_t light) const { return lights_[light].radiance; }

  // Irradiance at x on the side of unit normal n from light `light`'s front,
  // without the object and with it as an occluder (besides the static
  // scene). Both are the exact unoccluded irradiance (Lambert's formula) times
  // the visible fraction of the same `samples` stratified shadow rays,
  // weighted by their contributions (the ratio estimator of Emitters), so a
  // point the object leaves alone gets the same value twice. `object` may be
  // null: then both are the static value. Deterministic in (seed, samples).
  struct Direct {
    glm::dvec3 withoutObject{0.0}, withObject{0.0};
  };
  Direct irradiance(std::size_t light, const EmbreeScene& staticOccluders, const DynamicObject* object,
                    const glm::dvec3& x, const glm::dvec3& n, int samples, std::uint64_t seed) const;
  // The same summed over the lights, light l seeded with hashMix(seed, l).
  Direct irradiance(const EmbreeScene& staticOccluders, const DynamicObject* object, const glm::dvec3& x,
                    const glm::dvec3& n, int samples, std::uint64_t seed) const;
  // withObject - withoutObject of the same rays, summed over the lights, for
  // less: only the rays the object blocks are traced against the static
  // scene (the others change nothing), so a point far from the object's
  // shadow costs its exact term and a sphere test per ray.
  glm::dvec3 change(const EmbreeScene& staticOccluders, const DynamicObject& object, const glm::dvec3& x,
                    const glm::dvec3& n, int samples, std::uint64_t seed) const;

private:
  struct Light {
    glm::dvec3 normal, radiance, centre;
    double radius;
    Emitters exact; // this light alone: Lambert's formula and the sample points
  };
  // One shadow ray of a light's stratified set, leaving both surfaces along
  // their normals; `end` is the sample point on the light.
  struct ShadowRay {
    glm::dvec3 origin, direction, end;
    double length, weight;
  };
  // Calls visit(ray) for each of the `samples` rays from x that see the
  // light's front; returns the sum of their weights (cos_x cos_y / r^2).
  template <class Visit>
  double forEachShadowRay(const Light& light, const glm::dvec3& x, const glm::dvec3& n, int samples,
                          std::uint64_t seed, Visit&& visit) const;
  std::vector<Light> lights_;
  double sceneRadius_;
};

// Whether the segment from a to b passes within `radius` of `centre`.
bool segmentMeetsSphere(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& centre, double radius);

} // namespace vlf
