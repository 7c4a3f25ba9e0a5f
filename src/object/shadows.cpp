#include "object/shadows.h"

#include "field/emitters.h"
#include "util/error.h"
#include "util/names.h"
#include "field/propagation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vlf {

namespace {
using enum ObjectShadowMode;
constexpr Named<ObjectShadowMode> shadowNames[] = {{None, "none"}, {Hard, "hard"}, {Soft, "soft"}, {Full, "full"}, {Field, "field"}};
} // namespace

ObjectShadowMode parseObjectShadows(const std::string& name) { return valueNamed(shadowNames, name, "shadowMode", "mode"); }

const char* toString(ObjectShadowMode mode) { return nameIn(shadowNames, mode); }

void ObjectShadowSettings::validate() const {
  if (lightSamples < 1)
    throw InputError("object shadows: " + std::to_string(lightSamples) + " light samples; at least 1 is needed");
  if (objectRays < 1 || objectRays > ObjectGather::maxObjectRays)
    throw InputError("object shadows: " + std::to_string(objectRays) + " rays per direction; 1 to " +
                     std::to_string(ObjectGather::maxObjectRays) + " are allowed");
  if (stride < 1) throw InputError("object shadows: direction stride " + std::to_string(stride) + " must be at least 1");
}

ObjectInfluence::ObjectInfluence(const ObjectShading& statics, const DynamicObject& object,
                                 const ObjectLighting& lighting, const ObjectShadowSettings& settings)
    : statics_(statics), object_(object), lighting_(lighting), settings_(settings) {
  settings.validate();
  if (lighting.irradiance.size() != 2 * object.sampleCount())
    throw std::invalid_argument("ObjectInfluence: the lighting is not of this object");
}

bool ObjectInfluence::mayShadow(const glm::dvec3& x, double slack) const {
  // The cone from x to a light lies within the light's radius of the segment
  // to its centre: the object's sphere can reach into it only if it comes
  // that close to the segment.
  const EmitterLights& lights = statics_.lights();
  for (std::size_t l = 0; l < lights.size(); ++l)
    if (segmentMeetsSphere(x, lights.centre(l), object_.centre(), object_.radius() + lights.radius(l) + slack))
      return true;
  return false;
}

bool ObjectInfluence::aboveHorizon(const glm::dvec3& x, const glm::dvec3& n) const {
  return glm::dot(n, object_.centre() - x) > -object_.radius();
}

EmitterLights::Direct ObjectInfluence::directIrradiance(const glm::dvec3& x, const glm::dvec3& n,
                                                        std::uint64_t seed) const {
  return directIrradiance(x, n, settings_.lightSamples, seed);
}

EmitterLights::Direct ObjectInfluence::directIrradiance(const glm::dvec3& x, const glm::dvec3& n, int samples,
                                                        std::uint64_t seed) const {
  const EmitterLights& lights = statics_.lights();
  const EmbreeScene& occluders = statics_.staticEmbree();
  switch (settings_.mode) {
  case ObjectShadowMode::None: {
    const glm::dvec3 e = lights.irradiance(occluders, nullptr, x, n, samples, seed).withoutObject;
    return {e, e};
  }
  case ObjectShadowMode::Soft:
  case ObjectShadowMode::Full:
  case ObjectShadowMode::Field:
    return lights.irradiance(occluders, &object_, x, n, samples, seed);
  case ObjectShadowMode::Hard:
    break;
  }
  const double epsilon = rayOffset * occluders.scale();
  EmitterLights::Direct sum;
  for (std::size_t l = 0; l < lights.size(); ++l) {
    const glm::dvec3 e = lights.irradiance(l, occluders, nullptr, x, n, samples, hashMix(seed, l)).withoutObject;
    sum.withoutObject += e;
    const glm::dvec3 toCentre = lights.centre(l) - x;
    const double r = glm::length(toCentre);
    // The segment from x to the centre: static occluders first (a point they
    // already shadow has no light of this one for the object to take), then
    // the object; it ends at the centre, so nothing behind the light is hit.
    const bool blocked = e != glm::dvec3(0.0) && r > 2.0 * epsilon &&
                         segmentMeetsSphere(x, lights.centre(l), object_.centre(), object_.radius()) &&
                         !occluders.occluded(x, toCentre / r, epsilon, r - epsilon) &&
                         object_.embree().occluded(x, toCentre / r, epsilon, r - epsilon);
    if (!blocked) sum.withObject += e;
  }
  return sum;
}

glm::dvec3 ObjectInfluence::directChange(const glm::dvec3& x, const glm::dvec3& n, std::uint64_t seed) const {
  if (settings_.mode == ObjectShadowMode::None || !mayShadow(x)) return glm::dvec3(0.0);
  return directChange(x, n, settings_.lightSamples, seed);
}

glm::dvec3 ObjectInfluence::directChange(const glm::dvec3& x, const glm::dvec3& n, int samples,
                                         std::uint64_t seed) const {
  if (settings_.mode == ObjectShadowMode::Hard) {
    const EmitterLights::Direct d = directIrradiance(x, n, samples, seed);
    return d.withObject - d.withoutObject;
  }
  return statics_.lights().change(statics_.staticEmbree(), object_, x, n, samples, seed);
}

glm::dvec3 ObjectInfluence::indirectChange(const glm::dvec3& x, const glm::dvec3& n) const {
  if (settings_.mode != ObjectShadowMode::Full || !aboveHorizon(x, n)) return glm::dvec3(0.0);
  const ObjectGather& gather = statics_.gather();
  const DirectionSet& directions = gather.directions();
  // Only directions whose cell reaches into the cone of the object's bounding
  // sphere can see it: the cone's half-angle widened by the cell's radius.
  const glm::dvec3 toObject = object_.centre() - x;
  const double distance = glm::length(toObject), radius = object_.radius();
  const glm::dvec3 axis = distance > 0.0 ? toObject / distance : n; // (inside the sphere every direction is a candidate)
  const double cellRadius = std::sqrt(directions.solidAngle(0) / std::numbers::pi);
  const double coneCosine =
      distance > radius ? std::cos(std::min(std::numbers::pi, std::asin(radius / distance) + cellRadius)) : -1.0;
  const double epsilon = rayOffset * statics_.staticEmbree().scale();

  // Delta E = pi sum (L_object - L_field) cos Omega / sum cos Omega over the
  // hemisphere, the sum in the numerator over the directions the object covers.
  glm::dvec3 change(0.0);
  double cosines = 0.0;
  for (std::size_t i = 0; i < directions.size(); i += std::size_t(settings_.stride)) {
    const glm::dvec3 travel = directions.direction(i); // light arrives travelling along it
    const double c = -glm::dot(travel, n);
    if (c <= 0.0) continue;
    const double w = c * directions.solidAngle(i);
    cosines += w;
    if (-glm::dot(travel, axis) < coneCosine) continue;
    const ObjectGather::ObjectCover cover = gather.cover(object_, x, i, settings_.objectRays, epsilon);
    if (cover.hitCount == 0) continue;
    const ObjectGather::Incoming in = gather.incoming(x, i, cover.nearest, n);
    glm::dvec3 objectRadiance(0.0);
    for (int h = 0; h < cover.hitCount; ++h) {
      const ObjectGather::ObjectHit& hit = cover.hits[std::size_t(h)];
      objectRadiance += lighting_.radianceAt(object_, hit.triangle, hit.u, hit.v, hit.side);
    }
    // The object covers its share of the rays whose sources lie beyond it.
    const double share = cover.coverage() * in.fartherWeight;
    change += w * (share * objectRadiance / double(cover.hitCount) - cover.coverage() * in.farther);
  }
  return cosines > 0.0 ? std::numbers::pi * change / cosines : glm::dvec3(0.0);
}

glm::dvec3 ObjectInfluence::radianceChange(const SurfacePoint& point, const glm::dvec3& toEye,
                                           std::uint64_t seed) const {
  const Scene& scene = statics_.staticScene();
  const glm::dvec3 normal = scene.normal(point.triangle);
  const glm::dvec3 n = glm::dot(normal, toEye) >= 0.0 ? normal : -normal;
  const glm::dvec3 rho = scene.material(point.triangle).reflectance;
  if (rho == glm::dvec3(0.0)) return glm::dvec3(0.0);
  return rho / std::numbers::pi * (directChange(point.position, n, seed) + indirectChange(point.position, n));
}

ElementChanges ObjectInfluence::elementChanges() const {
  const Scene& scene = statics_.staticScene();
  const ElementMesh& elements = statics_.field().elements;
  const std::size_t sides = 2 * elements.size();
  ElementChanges result;
  result.directIrradiance.assign(sides, glm::dvec3(0.0));
  result.indirectIrradiance.assign(sides, glm::dvec3(0.0));
  result.radiance.assign(sides, glm::dvec3(0.0));
  if (settings_.mode == ObjectShadowMode::None) {
    result.skipped = sides;
    return result;
  }
  std::vector<unsigned char> evaluated(sides, 0);
  const int perPoint = std::max(1, settings_.lightSamples / 4);
  tbb::parallel_for(std::size_t(0), elements.size(), [&](std::size_t e) {
    const glm::dvec3 centroid = elements.centroid(scene, e);
    double reach = 0.0; // the element's circumradius about its centroid
    for (const glm::dvec3& corner : elements.corners(scene, e)) reach = std::max(reach, glm::distance(corner, centroid));
    const glm::dvec3 normal = scene.normal(elements.parent(e));
    const glm::dvec3 rho = scene.material(elements.parent(e)).reflectance;
    // The build's four direct-light points.
    const auto points = elements.quadrature(scene, e);
    const bool shadowable = mayShadow(centroid, reach);
    for (Side side : {Front, Back}) {
      const std::uint32_t x = sideIndex(std::uint32_t(e), side);
      const glm::dvec3 n = side == Front ? normal : -normal;
      // The element is flat: its points share the centroid's horizon.
      if (!aboveHorizon(centroid, n)) continue;
      evaluated[x] = 1;
      if (shadowable) {
        glm::dvec3 sum(0.0);
        for (int k = 0; k < 4; ++k)
          sum += points[k].weight * directChange(points[k].position, side == Front ? points[k].normal : -points[k].normal,
                                                 perPoint, hashMix(x, std::uint64_t(k)));
        result.directIrradiance[x] = sum;
      }
      result.indirectIrradiance[x] = indirectChange(centroid, n);
      result.radiance[x] = rho / std::numbers::pi * (result.directIrradiance[x] + result.indirectIrradiance[x]);
    }
  });
  for (unsigned char e : evaluated) (e ? result.evaluated : result.skipped) += 1;
  return result;
}

ObjectLighting shadeWithSceneResponse(const ObjectShading& statics, const DynamicObject& object,
                                      const ObjectShadingSettings& shading, const ObjectShadowSettings& shadows) {
  if (shadows.mode == ObjectShadowMode::None) return statics.shade(object, shading);
  return statics.shade(object, shading, [&](const ObjectLighting& first) {
    return ObjectInfluence(statics, object, first, shadows).elementChanges().radiance;
  });
}

} // namespace vlf
