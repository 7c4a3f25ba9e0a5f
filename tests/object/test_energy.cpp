#include "object/energy.h"

#include "scenes_for_tests.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace vlf;

namespace {

LightField build(const Scene& scene, double elementSize, std::size_t directions = 300) {
  FieldParameters p;
  p.directions = directions;
  p.resolution = 64;
  p.elementSize = elementSize;
  p.tolerance = 1e-5;
  BuildOptions o;
  o.quiet = true;
  return buildLightField(scene, p, o);
}

ObjectTransform at(const glm::dvec3& position, double scale) {
  ObjectTransform t;
  t.translation = position;
  t.scale = scale;
  return t;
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
    EXPECT_NEAR(energy.absorbed[c] + energy.reemitted[c], energy.intercepted[c], 1e-12 * energy.intercepted[c]);
    EXPECT_NEAR(energy.absorbed[c], 0.5 * energy.intercepted[c], 1e-12 * energy.intercepted[c]);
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
