#pragma once
// Embree scene over the static triangles. Embree works in float, so geometry is
// handed to it in a normalised frame (centre at the origin, bounding radius 1):
// results then do not depend on the scene's scale or translation.
#include "geometry/scene.h"

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>

namespace vlf {

// Rays leave a surface, and step past a crossing, this far relative to the
// radius of the geometry they are traced against: well above Embree's float
// precision in its normalised frame (radius 1), well below any feature of a
// scene. The one rule for every ray offset.
constexpr double rayOffset = 1e-5;

class EmbreeScene {
public:
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  // local = (world - centre) / scale
  const glm::dvec3& centre() const { return centre_; }
  double scale() const { return scale_; }
  glm::dvec3 toLocal(const glm::dvec3& world) const { return (world - centre_) / scale_; }

  struct Hit {
    double t;              // world units along the unit direction
    std::uint32_t triangle;
    double u, v;           // hit = (1-u-v) p0 + u p1 + v p2
  };
  // World-space ray with a unit direction; tnear and tfar in world units.
  std::optional<Hit> intersect(const glm::dvec3& origin, const glm::dvec3& direction, double tnear, double tfar) const;
  bool occluded(const glm::dvec3& origin, const glm::dvec3& direction, double tnear, double tfar) const;
  // Lane k of a packet: a ray from the world point `origin` along the unit
  // `direction`, starting at the origin, all geometry visible; its tfar is
  // the caller's (in the local frame).
  void startRay(RTCRay8& ray, int k, const glm::dvec3& origin, const glm::dvec3& direction) const;

private:
  RTCScene scene_ = nullptr;
  glm::dvec3 centre_{0.0};
  double scale_ = 1.0;
};

// The process-wide Embree device.
RTCDevice embreeDevice();

} // namespace vlf
