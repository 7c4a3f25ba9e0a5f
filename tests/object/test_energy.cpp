#include "object/energy.h"

#include "fields_for_tests.h"
#include "scenes_for_tests.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <iostream>

using namespace vlf;
using fields::at;

namespace {

LightField build(const Scene& scene, double elementSize, std::size_t directions = 300) {
  return fields::build(scene, fields::parameters(directions, 64, elementSize));
}

ObjectEnergy energyOf(const Scene& scene, const LightField& field, const DynamicObject& object, ObjectShadingMode mode) {
  const EmbreeScene embree(scene);
  const ObjectShading shading(scene, field, embree);
  const ObjectLighting lighting = shading.shade(object, ObjectShadingSettings{.mode = mode});
  ObjectShadowSettings none;
  none.mode = ObjectShadowMode::None;
  const ElementChanges changes = ObjectInfluence(shading, object, lighting, none).elementChanges();
  return objectEnergy(object, lighting, scene, field.elements, changes);
}

// A closed grey box of side 2 (rho 0.5, no emission) with a lamp of half side
// 0.3 just under its ceiling, facing down.
Scene litBox() {
  Scene scene = scenes::furnaceBox(0.5, 0.0, 2.0);
  scene.materials.push_back({"lamp", glm::dvec3(0.0), glm::dvec3(5.0)});
  scenes::addQuad(scene, {0.7, 1.98, 0.7}, {1.3, 1.98, 0.7}, {1.3, 1.98, 1.3}, {0.7, 1.98, 1.3}, 1);
  return scene;
}

} // namespace

TEST(ObjectEnergy, InAClosedSceneTheStaticSurfacesLoseWhatTheObjectAbsorbs) {
  const Scene scene = litBox();
  const LightField field = build(scene, 0.1);
  const EmbreeScene embree(scene);
  const ObjectShading shading(scene, field, embree);
  const DynamicObject sphere(makeSphere(3), "sphere", at({1.0, 0.8, 1.1}, 0.3), glm::dvec3(0.5));
  const ObjectLighting lighting = shading.shade(sphere, ObjectShadingSettings{.mode = ObjectShadingMode::Full});
  // Only full shadows account for the indirect light the object takes.
  ObjectShadowSettings full;
  full.mode = ObjectShadowMode::Full;
  const ObjectInfluence influence(shading, sphere, lighting, full);
  const ElementChanges changes = influence.elementChanges();
  const ObjectEnergy energy = objectEnergy(sphere, lighting, scene, field.elements, changes);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GT(energy.intercepted[c], 0.0);
  }
  std::cout << energy.toJson().dump(2) << "\n";
  EXPECT_LT(energy.closedImbalance(), 0.01);
}

TEST(ObjectEnergy, UnderALampTheFloorLosesTheDirectLightTheObjectIntercepts) {
  // Nothing reflects but the object; a floor wide enough to catch every ray
  // the sphere stops. The floor's direct loss is the sphere's direct gain.
  const Scene scene = scenes::squareEmitterOverFloor(0.3, 2.0, 4.0, 6.0);
  const LightField field = build(scene, 0.1);
  const EmbreeScene embree(scene);
  const ObjectShading shading(scene, field, embree);
  const DynamicObject sphere(makeSphere(3), "sphere", at({0.2, 1.0, -0.1}, 0.3), glm::dvec3(0.5));
  const ObjectLighting lighting = shading.shade(sphere, ObjectShadingSettings{.mode = ObjectShadingMode::Full});
  ObjectShadowSettings soft;
  soft.mode = ObjectShadowMode::Soft;
  const ElementChanges changes = ObjectInfluence(shading, sphere, lighting, soft).elementChanges();
  double intercepted = 0.0, lost = 0.0;
  for (std::size_t s = 0; s < sphere.sampleCount(); ++s) intercepted += lighting.directIrradiance[2 * s].x * sphere.sampleArea(s);
  for (std::size_t x = 0; x < changes.directIrradiance.size(); ++x)
    lost -= changes.directIrradiance[x].x * field.elements.area(x / 2);
  std::cout << "intercepted " << intercepted << " lost " << lost << "\n";
  EXPECT_NEAR(lost / intercepted, 1.0, 0.01);
}

TEST(ObjectEnergy, InTheFurnaceAConvexObjectInterceptsPiTimesItsAreaTimesTheRadiance) {
  // Radiance 2 everywhere inside: each point of a convex object's outside
  // receives pi * 2, its inside nothing. Exact but for rounding (measured
  // 4e-15) in the modes that gather the field over the hemisphere.
  const Scene scene = scenes::furnaceBox(0.5, 1.0, 2.0);
  const LightField field = build(scene, 0.1);
  const DynamicObject sphere(makeSphere(3), "sphere", at({1.0, 0.9, 1.1}, 0.3), glm::dvec3(0.5));
  const double expected = std::numbers::pi * scenes::totalArea(sphere.mesh()) * 2.0;
  for (const ObjectShadingMode mode : {ObjectShadingMode::Advanced, ObjectShadingMode::Full}) {
    const ObjectEnergy energy = energyOf(scene, field, sphere, mode);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(energy.intercepted[c], expected, 1e-12 * expected) << toString(mode);
  }
}

TEST(ObjectEnergy, UnderALampASphereInterceptsWhatTheLampSendsIntoItsSolidAngle) {
  // Nothing reflects. A Lambertian patch dA of radiance L sends into the
  // cone of half-angle a around a direction at angle t to its normal
  // L dA pi sin^2(a) cos(t): a sphere of radius r at distance d intercepts
  // L pi r^2 cos(t) / d^2 dA from it, summed here over the lamp.
  const double s = 0.3, h = 2.0, L = 4.0;
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 6.0);
  const LightField field = build(scene, 0.1);
  const glm::dvec3 centre(0.2, 1.0, -0.1);
  const DynamicObject sphere(makeSphere(3), "sphere", at(centre, 0.3), glm::dvec3(0.5));
  // The icosphere's mean projected area is a quarter of its area (Cauchy).
  const double projectedArea = scenes::totalArea(sphere.mesh()) / 4.0;
  const int n = 400;
  const double patchArea = (2 * s / n) * (2 * s / n);
  double expected = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 patch(-s + (i + 0.5) * 2 * s / n, h, -s + (j + 0.5) * 2 * s / n);
      const glm::dvec3 toCentre = centre - patch;
      const double d2 = glm::dot(toCentre, toCentre);
      expected += L * projectedArea * (-toCentre.y / std::sqrt(d2)) / d2 * patchArea;
    }
  // Full shading samples the lamp itself (measured 1.4e-5 off); advanced
  // shading leaves the lamp to the field's directions, 20% off here.
  const ObjectEnergy energy = energyOf(scene, field, sphere, ObjectShadingMode::Full);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(energy.intercepted[c], expected, 5e-4 * expected);
}
