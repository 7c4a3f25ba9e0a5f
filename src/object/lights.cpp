#include "object/lights.h"

#include <algorithm>
#include <cmath>

namespace vlf {

bool segmentMeetsSphere(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& centre, double radius) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0.0 ? std::clamp(glm::dot(centre - a, ab) / length2, 0.0, 1.0) : 0.0;
  const glm::dvec3 nearest = a + t * ab - centre;
  return glm::dot(nearest, nearest) <= radius * radius;
}

EmitterLights::EmitterLights(const Scene& scene) : sceneRadius_(std::max(scene.bounds().radius(), 1e-300)) {
  for (const std::vector<std::size_t>& triangles : joinLamps(scene)) {
    const Material& material = scene.material(triangles.front());
    Scene alone;
    alone.materials.push_back(material);
    glm::dvec3 centre(0.0);
    double area = 0.0;
    for (std::size_t t : triangles) {
      const glm::dvec3 p0 = scene.vertex(t, 0);
      area += scene.area(t);
      centre += scene.area(t) * (p0 + scene.vertex(t, 1) + scene.vertex(t, 2)) / 3.0;
      const auto base = std::uint32_t(alone.positions.size());
      for (int c = 0; c < 3; ++c) alone.positions.push_back(scene.vertex(t, c));
      alone.triangles.emplace_back(base, base + 1, base + 2);
      alone.triangleMaterial.push_back(0);
    }
    centre /= area;
    double radius = 0.0;
    for (const glm::dvec3& p : alone.positions) radius = std::max(radius, glm::distance(p, centre));
    lights_.push_back({scene.normal(triangles.front()), material.emission, centre,
                       radius, Emitters(alone)});
  }
}

template <class Visit>
double EmitterLights::forEachShadowRay(const Light& light, const glm::dvec3& x, const glm::dvec3& n, int samples,
                                       std::uint64_t seed, Visit&& visit) const {
  const double epsilon = rayOffset * sceneRadius_;
  // A Hammersley set shifted by a per-seed offset (Cranley-Patterson
  // rotation); the first coordinate picks the triangle and, rescaled, serves
  // on it as well.
  const double shiftA = unitFromHash(hashMix(seed, 0x51)), shiftB = unitFromHash(hashMix(seed, 0x52));
  double total = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double a = std::fmod((k + 0.5) / samples + shiftA, 1.0);
    const double b = std::fmod(radicalInverse2(std::uint32_t(k)) + shiftB, 1.0);
    // All the light's triangles share one emission, so the pick by power is a pick by area.
    const glm::dvec3 y = light.exact.samplePoint(a, b).position;
    const glm::dvec3 toLight = y - x;
    const double r2 = glm::dot(toLight, toLight);
    if (r2 <= 0.0) continue;
    const double r = std::sqrt(r2);
    const glm::dvec3 d = toLight / r;
    const double cosReceiver = glm::dot(n, d), cosEmitter = -glm::dot(light.normal, d);
    if (cosReceiver <= 0.0 || cosEmitter <= 0.0) continue;
    // The integrand Le cos_x cos_y / r^2 over a uniform area density: Le and
    // the density are the same for every sample and cancel in the ratio.
    const double weight = cosReceiver * cosEmitter / r2;
    total += weight;
    // Both ends leave their surfaces along the normals (as Emitters does): a
    // ray grazing either surface would meet it within float rounding.
    const glm::dvec3 origin = x + epsilon * n, toSample = y + epsilon * light.normal - origin;
    const double length = glm::length(toSample);
    visit(ShadowRay{origin, toSample / length, y, length, weight});
  }
  return total;
}

EmitterLights::Direct EmitterLights::irradiance(std::size_t index, const EmbreeScene& staticOccluders,
                                                const DynamicObject* object, const glm::dvec3& x, const glm::dvec3& n,
                                                int samples, std::uint64_t seed) const {
  const Light& light = lights_[index];
  const glm::dvec3 exact = light.exact.unoccludedIrradiance(x, n);
  if (exact == glm::dvec3(0.0) || samples <= 0) return {exact, exact};
  const double objectEpsilon = object ? rayOffset * object->radius() : 0.0;
  double visibleStatic = 0.0, visibleBoth = 0.0;
  const double total = forEachShadowRay(light, x, n, samples, seed, [&](const ShadowRay& ray) {
    // Static visibility first: where a static occluder already blocks the
    // ray, the object has nothing to take.
    if (staticOccluders.occluded(ray.origin, ray.direction, 0.0, ray.length)) return;
    visibleStatic += ray.weight;
    if (object && segmentMeetsSphere(x, ray.end, object->centre(), object->radius()) &&
        object->embree().occluded(ray.origin, ray.direction, objectEpsilon, ray.length))
      return;
    visibleBoth += ray.weight;
  });
  // No sample landed where the light is seen (a sliver at the horizon): take it as unoccluded.
  if (total <= 0.0) return {exact, exact};
  return {exact * (visibleStatic / total), exact * (visibleBoth / total)};
}

glm::dvec3 EmitterLights::change(const EmbreeScene& staticOccluders, const DynamicObject& object, const glm::dvec3& x,
                                 const glm::dvec3& n, int samples, std::uint64_t seed) const {
  glm::dvec3 sum(0.0);
  const double objectEpsilon = rayOffset * object.radius();
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    const Light& light = lights_[l];
    if (samples <= 0) continue;
    double blocked = 0.0;
    const double total = forEachShadowRay(light, x, n, samples, hashMix(seed, l), [&](const ShadowRay& ray) {
      if (segmentMeetsSphere(x, ray.end, object.centre(), object.radius()) &&
          object.embree().occluded(ray.origin, ray.direction, objectEpsilon, ray.length) &&
          !staticOccluders.occluded(ray.origin, ray.direction, 0.0, ray.length))
        blocked += ray.weight;
    });
    // The exact light (the costly part) only where the object takes some.
    if (blocked > 0.0 && total > 0.0) sum -= light.exact.unoccludedIrradiance(x, n) * (blocked / total);
  }
  return sum;
}

EmitterLights::Direct EmitterLights::irradiance(const EmbreeScene& staticOccluders, const DynamicObject* object,
                                                const glm::dvec3& x, const glm::dvec3& n, int samples,
                                                std::uint64_t seed) const {
  Direct sum;
  for (std::size_t l = 0; l < lights_.size(); ++l) {
    const Direct d = irradiance(l, staticOccluders, object, x, n, samples, hashMix(seed, l));
    sum.withoutObject += d.withoutObject;
    sum.withObject += d.withObject;
  }
  return sum;
}

} // namespace vlf
