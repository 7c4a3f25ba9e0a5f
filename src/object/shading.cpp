#include "object/shading.h"

#include "field/emitters.h"
#include "util/error.h"
#include "util/names.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace vlf {

namespace {


glm::dvec3 facingNormal(const DynamicObject& object, std::size_t sample, int side) {
  return side == Front ? object.sampleNormal(sample) : -object.sampleNormal(sample);
}

// A direction from a sample whose ray meets the object before the static
// source: it brings weight times the object's radiance at the hit.
struct SelfLink {
  double weight;
  DynamicObject::Interpolation hit;
  Side side; // the side of the hit surface that faces the sample
};

using enum ObjectShadingMode;
constexpr Named<ObjectShadingMode> shadingNames[] = {{Simple, "simple"}, {Advanced, "advanced"}, {Full, "full"}, {Field, "field"}};
} // namespace

ObjectShadingMode parseObjectShading(const std::string& name) { return valueNamed(shadingNames, name, "shadingMode", "mode"); }

const char* toString(ObjectShadingMode mode) { return nameIn(shadingNames, mode); }

void ObjectShadingSettings::validate() const {
  if (stride < 1) throw InputError("object shading: direction stride " + std::to_string(stride) + " must be at least 1");
  if (lightSamples < 1)
    throw InputError("object shading: " + std::to_string(lightSamples) + " light samples; at least 1 is needed");
  if (!(tolerance > 0.0) || !(tolerance < 1.0))
    throw InputError("object shading: interreflection tolerance " + std::to_string(tolerance) + " must be in (0, 1)");
  if (objectRays < 1 || objectRays > ObjectGather::maxObjectRays)
    throw InputError("object shading: " + std::to_string(objectRays) + " rays per direction; 1 to " +
                     std::to_string(ObjectGather::maxObjectRays) + " are allowed");
  if (maxBounces < 0) throw InputError("object shading: maxBounces " + std::to_string(maxBounces) + " must be >= 0");
}

glm::dvec3 ObjectLighting::radianceAt(const DynamicObject& object, std::uint32_t triangle, double u, double v,
                                      Side side) const {
  const DynamicObject::Interpolation in = object.interpolation(triangle, u, v);
  glm::dvec3 sum(0.0);
  for (int k = 0; k < 3; ++k) sum += in.weight[k] * radiance[2 * in.sample[k] + side];
  return sum;
}

glm::dvec3 ObjectLighting::radianceAt(const DynamicObject& object, std::uint32_t triangle, double u, double v,
                                      Side side, const glm::dvec3& direct) const {
  const DynamicObject::Interpolation in = object.interpolation(triangle, u, v);
  glm::dvec3 sum(0.0), reflectance(0.0);
  for (int k = 0; k < 3; ++k) {
    const std::size_t x = 2 * in.sample[k] + side;
    const glm::dvec3& rho = object.sampleReflectance(in.sample[k]);
    sum += in.weight[k] * (radiance[x] - rho / std::numbers::pi * directIrradiance[x]);
    reflectance += in.weight[k] * rho;
  }
  return sum + reflectance / std::numbers::pi * direct;
}

glm::dvec3 ObjectShading::directOnObject(const DynamicObject& object, const glm::dvec3& p, const glm::dvec3& n,
                                         int samples, std::uint64_t seed) const {
  const DynamicObject* selfOccluder = object.convex() ? nullptr : &object;
  return lights_.irradiance(embree_, selfOccluder, p + rayOffset * object.radius() * n, n, samples, seed).withObject;
}

ObjectShading::ObjectShading(const Scene& staticScene, const LightField& field, const EmbreeScene& staticEmbree)
    : scene_(staticScene), field_(field), embree_(staticEmbree), fieldGather_(staticScene, field), objectGather_(staticScene, field),
      lights_(staticScene) {
  for (std::size_t t = 0; t < staticScene.triangleCount(); ++t) {
    const Material& m = staticScene.material(t);
    if (!m.emits()) continue;
    const glm::dvec3 centroid = (staticScene.vertex(t, 0) + staticScene.vertex(t, 1) + staticScene.vertex(t, 2)) / 3.0;
    pointLights_.push_back({centroid, staticScene.normal(t), m.emission * staticScene.area(t)});
  }
}

namespace {
// The mode and the radiance of a lighting whose irradiance is known.
ObjectLighting& completed(ObjectLighting& lighting, const DynamicObject& object, ObjectShadingMode mode) {
  lighting.mode = mode;
  lighting.radiance.resize(lighting.irradiance.size());
  for (std::size_t x = 0; x < lighting.irradiance.size(); ++x)
    lighting.radiance[x] = object.sampleReflectance(x / 2) / std::numbers::pi * lighting.irradiance[x];
  return lighting;
}
} // namespace

ObjectLighting ObjectShading::shade(const DynamicObject& object, const ObjectShadingSettings& settings,
                                    const SceneResponse& response) const {
  settings.validate();
  ObjectLighting lighting;
  switch (settings.mode) {
  case ObjectShadingMode::Simple: lighting = shadeSimple(object); break;
  case ObjectShadingMode::Advanced: lighting = shadeAdvanced(object, settings); break;
  case ObjectShadingMode::Full: return shadeFull(object, settings, response);
  case ObjectShadingMode::Field:
    throw std::invalid_argument("ObjectShading::shade: the field mode is FieldCoupling::place's");
  }
  return completed(lighting, object, settings.mode);
}

ObjectLighting ObjectShading::shadeSimple(const DynamicObject& object) const {
  ObjectLighting lighting;
  lighting.irradiance.assign(2 * object.sampleCount(), glm::dvec3(0.0));
  tbb::parallel_for(std::size_t(0), object.sampleCount(), [&](std::size_t s) {
    for (int side = 0; side < object.sides(); ++side) {
      const glm::dvec3 x = object.samplePosition(s), n = facingNormal(object, s, side);
      glm::dvec3 sum(0.0);
      for (const PointLight& light : pointLights_) {
        const glm::dvec3 toLight = light.position - x;
        const double r2 = glm::dot(toLight, toLight);
        const glm::dvec3 d = toLight / std::sqrt(r2);
        const double cosReceiver = glm::dot(n, d), cosEmitter = -glm::dot(light.normal, d);
        // E = I cos_e cos_x / r^2 with I = Le A: the triangle's radiant intensity along its normal.
        if (cosReceiver > 0.0 && cosEmitter > 0.0) sum += light.intensity * (cosEmitter * cosReceiver / r2);
      }
      lighting.irradiance[2 * s + side] = sum;
    }
  });
  lighting.directIrradiance = lighting.irradiance;
  return lighting;
}

ObjectLighting ObjectShading::shadeAdvanced(const DynamicObject& object, const ObjectShadingSettings& settings) const {
  ObjectLighting lighting;
  lighting.irradiance.assign(2 * object.sampleCount(), glm::dvec3(0.0));
  lighting.directIrradiance.assign(2 * object.sampleCount(), glm::dvec3(0.0));
  tbb::parallel_for(std::size_t(0), object.sampleCount(), [&](std::size_t s) {
    for (int side = 0; side < object.sides(); ++side)
      lighting.irradiance[2 * s + side] =
          fieldGather_.irradiance(object.samplePosition(s), facingNormal(object, s, side), settings.stride);
  });
  return lighting;
}

namespace {

// A static element side's share of a sample side's irradiance: linear in its
// radiance, so that the irradiance can be evaluated again for changed
// radiance without tracing again.
struct FieldTerm {
  std::uint32_t side;
  double coefficient;
};

// What each sample side 2 s + k receives from outside the object (direct
// light, and the field's indirect light past the object as field terms), and
// its links to the object.
struct ExternalLight {
  std::vector<glm::dvec3> direct;
  std::vector<std::vector<FieldTerm>> fieldTerms;
  std::vector<std::vector<SelfLink>> links;
};

// E = pi sum L_i cos_i Omega_i / sum cos_i Omega_i over the hemisphere of
// sample side x at p facing n, L_i from the field or, where the object covers
// direction i, from the object.
void gatherSide(const ObjectShading& shading, const DynamicObject& object, const ObjectShadingSettings& settings,
                const glm::dvec3& p, const glm::dvec3& n, std::vector<FieldTerm>& terms,
                std::vector<SelfLink>& links) {
  const ObjectGather& gather = shading.gather();
  const DirectionSet& directions = gather.directions();
  const double offset = rayOffset * object.radius();
  const bool selfOccluding = !object.convex();
  double cosines = 0.0;
  for (std::size_t i = 0; i < directions.size(); i += std::size_t(settings.stride)) {
    const double c = -glm::dot(directions.direction(i), n); // light arrives travelling along direction i
    if (c <= 0.0) continue;
    const double w = c * directions.solidAngle(i);
    cosines += w;
    ObjectGather::ObjectCover cover;
    if (selfOccluding) cover = gather.cover(object, p, i, settings.objectRays, offset);
    const double beyond = selfOccluding ? 1.0 - cover.coverage() : 1.0; // of the sources past the object
    const ObjectGather::Sources found = gather.sources(p, i, cover.nearest, n);
    for (int k = 0; k < found.count; ++k) {
      const ObjectGather::Source& source = found.source[std::size_t(k)];
      terms.push_back({source.side, w * source.weight * (source.nearer ? 1.0 : beyond)});
    }
    if (cover.hitCount == 0 || found.fartherWeight <= 0.0) continue;
    const double perHit = w * cover.coverage() * found.fartherWeight / cover.hitCount;
    for (int h = 0; h < cover.hitCount; ++h) {
      const ObjectGather::ObjectHit& hit = cover.hits[std::size_t(h)];
      links.push_back({perHit, object.interpolation(hit.triangle, hit.u, hit.v), hit.side});
    }
  }
  if (cosines <= 0.0) {
    terms.clear();
    links.clear();
    return;
  }
  for (FieldTerm& term : terms) term.coefficient *= std::numbers::pi / cosines;
  for (SelfLink& link : links) link.weight *= std::numbers::pi / cosines;
}

ExternalLight gatherExternal(const ObjectShading& shading, const DynamicObject& object,
                             const ObjectShadingSettings& settings) {
  const std::size_t sides = 2 * object.sampleCount();
  ExternalLight external{std::vector<glm::dvec3>(sides, glm::dvec3(0.0)), std::vector<std::vector<FieldTerm>>(sides),
                         std::vector<std::vector<SelfLink>>(sides)};
  tbb::parallel_for(std::size_t(0), object.sampleCount(), [&](std::size_t s) {
    for (int side = 0; side < object.sides(); ++side) {
      const std::size_t x = 2 * s + std::size_t(side);
      const glm::dvec3 p = object.samplePosition(s), n = facingNormal(object, s, side);
      external.direct[x] = shading.directOnObject(object, p, n, settings.lightSamples, hashMix(s, std::uint64_t(side)));
      gatherSide(shading, object, settings, p, n, external.fieldTerms[x], external.links[x]);
    }
  });
  return external;
}

// The object's lighting for given static radiance: external light, then
// interreflection by Jacobi iteration, E = external + sum_links w L(hit),
// L = rho / pi E, which converges like (rho times the fraction of the
// hemisphere the object sees of itself)^k.
ObjectLighting interreflect(const DynamicObject& object, const ObjectShadingSettings& settings,
                            const ExternalLight& light, const std::vector<glm::dvec3>& indirect) {
  const std::size_t sides = light.direct.size();
  std::vector<glm::dvec3> external(sides);
  tbb::parallel_for(std::size_t(0), sides, [&](std::size_t x) {
    glm::dvec3 sum = light.direct[x];
    for (const FieldTerm& term : light.fieldTerms[x]) sum += term.coefficient * indirect[term.side];
    external[x] = sum;
  });
  std::vector<glm::dvec3> E = external, next(sides);
  double largest = 0.0;
  for (const glm::dvec3& e : external) largest = std::max({largest, e.x, e.y, e.z});
  int bounce = 0;
  for (; bounce < settings.maxBounces; ++bounce) {
    std::vector<double> change(sides, 0.0);
    tbb::parallel_for(std::size_t(0), sides, [&](std::size_t x) {
      glm::dvec3 sum = external[x];
      for (const SelfLink& link : light.links[x])
        for (int k = 0; k < 3; ++k) {
          const std::size_t s = link.hit.sample[k];
          sum += link.weight * link.hit.weight[k] * object.sampleReflectance(s) / std::numbers::pi * E[2 * s + link.side];
        }
      next[x] = sum;
      const glm::dvec3 d = glm::abs(sum - E[x]);
      change[x] = std::max({d.x, d.y, d.z});
    });
    std::swap(E, next);
    if (*std::max_element(change.begin(), change.end()) <= settings.tolerance * largest) {
      ++bounce;
      break;
    }
  }
  ObjectLighting lighting;
  lighting.directIrradiance = light.direct;
  lighting.bounces = bounce;
  lighting.irradiance = std::move(E);
  return completed(lighting, object, ObjectShadingMode::Full);
}

} // namespace

ObjectLighting ObjectShading::shadeFull(const DynamicObject& object, const ObjectShadingSettings& settings,
                                        const SceneResponse& response) const {
  const ExternalLight external = gatherExternal(*this, object, settings);
  const std::vector<glm::dvec3>& statics = objectGather_.indirectRadiance();
  ObjectLighting lighting = interreflect(object, settings, external, statics);
  if (!response) return lighting;
  std::vector<glm::dvec3> changed = response(lighting);
  if (changed.size() != statics.size())
    throw std::invalid_argument("shade: the scene's response is not one radiance change per static element side");
  for (std::size_t k = 0; k < changed.size(); ++k) changed[k] += statics[k];
  return interreflect(object, settings, external, changed);
}

} // namespace vlf
