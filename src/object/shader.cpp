#include "object/shader.h"

#include <numbers>
#include <stdexcept>

namespace vlf {

ObjectShader::ObjectShader(const Scene& staticScene, const FieldShading& staticShading, const LightField& field,
                           const DynamicObject& object, const ObjectLighting& lighting,
                           const ObjectInfluence& influence, const ElementChanges& changes)
    : scene_(staticScene), staticShading_(staticShading), field_(field), object_(object), lighting_(lighting),
      influence_(influence) {
  if (changes.radiance.size() != 2 * field.elements.size())
    throw std::invalid_argument("ObjectShader: the element changes are not of this field");
  indirectChange_ = staticShading.smoothed(changes.indirectIrradiance);
  radianceChange_ = staticShading.smoothed(changes.radiance);
}

glm::dvec3 ObjectShader::radiance(const EmbreeScene& occluders, const SurfacePoint& point, const glm::dvec3& toEye,
                                  const ShadingSettings& settings, SampleRandom& random) const {
  const auto staticTriangles = std::uint32_t(scene_.triangleCount());
  if (point.triangle >= staticTriangles) {
    const std::uint32_t t = point.triangle - staticTriangles;
    const glm::dvec3& normal = object_.triangleNormal(t);
    const Side side = glm::dot(normal, toEye) >= 0.0 ? Front : Back;
    if (settings.mode != FieldMode::Hybrid || lighting_.mode != ObjectShadingMode::Full)
      return lighting_.radianceAt(object_, t, point.u, point.v, side);
    // Hybrid: the direct light per point, on this facet, as on the static surfaces.
    const auto seed = std::uint64_t(random.uniform() * 4294967296.0);
    const glm::dvec3 direct = influence_.statics().directOnObject(object_, point.position, side == Front ? normal : -normal,
                                                                  settings.lightSamples, seed);
    return lighting_.radianceAt(object_, t, point.u, point.v, side, direct);
  }
  const glm::dvec3 normal = scene_.normal(point.triangle);
  const Side side = glm::dot(normal, toEye) >= 0.0 ? Front : Back;
  if (settings.mode != FieldMode::Hybrid)
    return staticShading_.radiance(occluders, point, toEye, settings, random) +
           staticShading_.interpolate(radianceChange_, point, side);

  const Material& material = scene_.material(point.triangle);
  const glm::dvec3 emitted = side == Front ? material.emission : glm::dvec3(0.0);
  if (material.reflectance == glm::dvec3(0.0)) return emitted;
  // A seed for the shadow rays from this image sample's own stream.
  const auto seed = std::uint64_t(random.uniform() * 4294967296.0);
  const glm::dvec3 direct =
      influence_.directIrradiance(point.position, side == Front ? normal : -normal, settings.lightSamples, seed)
          .withObject;
  // L = Le + rho / pi (E_direct + E_indirect + Delta E_indirect). The object
  // takes no more than the field brings: only discretisation could take the
  // indirect sum below zero.
  const glm::dvec3 indirect =
      glm::max(staticShading_.smoothIndirectIrradiance(point, side) + staticShading_.interpolate(indirectChange_, point, side),
               glm::dvec3(0.0));
  return emitted + material.reflectance / std::numbers::pi * (direct + indirect);
}

} // namespace vlf
