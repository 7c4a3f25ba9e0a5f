#include "object/lights.h"

#include "geometry/obj_loader.h"
#include "scenes_for_tests.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>

using namespace vlf;

TEST(EmitterLights, AQuadLampIsOneLightWithItsCentre) {
  const Scene cornell = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  const EmitterLights lights(cornell);
  ASSERT_EQ(lights.size(), 1u);
  // The Cornell lamp spans x 213..343, z 227..332 just below the ceiling.
  EXPECT_NEAR(lights.centre(0).x, 278.0, 1.0);
  EXPECT_NEAR(lights.centre(0).z, 279.5, 1.0);
  EXPECT_GT(lights.centre(0).y, 548.0);
  EXPECT_NEAR(lights.radius(0), 0.5 * std::hypot(130.0, 105.0), 1.0);
}

TEST(EmitterLights, SeparateLampsAndDifferentEmissionsAreSeparateLights) {
  Scene scene = scenes::squareEmitterOverFloor(0.2, 1.0, 1.0, 2.0);
  scene.materials.push_back({"other", glm::dvec3(0.0), glm::dvec3(2.0)});
  // A second lamp far away, and a third sharing an edge with the first but of another emission.
  scenes::addQuad(scene, {1, 1, -0.2}, {1.4, 1, -0.2}, {1.4, 1, 0.2}, {1, 1, 0.2}, 1);
  scenes::addQuad(scene, {0.2, 1, -0.2}, {0.6, 1, -0.2}, {0.6, 1, 0.2}, {0.2, 1, 0.2}, 2);
  EXPECT_EQ(EmitterLights(scene).size(), 3u);
}

TEST(EmitterLights, UnoccludedIrradianceIsLambertsAndTheObjectCastsItsShadow) {
  const double s = 0.25, h = 1.0, L = 3.0;
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 2.0);
  const EmbreeScene embree(scene);
  const EmitterLights lights(scene);
  const glm::dvec3 x(0.0), up(0, 1, 0);
  const EmitterLights::Direct free = lights.irradiance(embree, nullptr, x, up, 16, 7);
  EXPECT_NEAR(free.withoutObject.x, scenes::squareEmitterIrradiance(s, h, L), 1e-9);
  EXPECT_EQ(free.withObject, free.withoutObject);

  // A cube wider than the lamp's cone at mid-height: an umbra.
  ObjectTransform t;
  t.scale = 0.5;
  t.translation = {0, 0.5, 0};
  const DynamicObject cube(makeCube(), "cube", t);
  const EmitterLights::Direct shadowed = lights.irradiance(embree, &cube, x, up, 16, 7);
  EXPECT_EQ(shadowed.withoutObject, free.withoutObject);
  EXPECT_EQ(shadowed.withObject, glm::dvec3(0.0));

  // Moved aside, the same rays see the lamp again: the very same value.
  t.translation = {3, 0.5, 0};
  const DynamicObject aside(makeCube(), "cube", t);
  EXPECT_EQ(lights.irradiance(embree, &aside, x, up, 16, 7).withObject, free.withoutObject);
}

TEST(EmitterLights, SegmentMeetsSphere) {
  EXPECT_TRUE(segmentMeetsSphere({0, 0, 0}, {2, 0, 0}, {1, 0.5, 0}, 0.6));
  EXPECT_FALSE(segmentMeetsSphere({0, 0, 0}, {2, 0, 0}, {1, 0.7, 0}, 0.6));
  EXPECT_FALSE(segmentMeetsSphere({0, 0, 0}, {2, 0, 0}, {3, 0, 0}, 0.9)); // beyond the end
  EXPECT_TRUE(segmentMeetsSphere({0, 0, 0}, {2, 0, 0}, {3, 0, 0}, 1.0));
}

TEST(EmitterLights, TheChangeIsWhatTheObjectTakesByTheSameRays) {
  // change() traces against the static scene only the rays the object
  // blocks; it must give withObject - withoutObject of the full evaluation,
  // in the penumbra, the umbra and outside the shadow, and with a static
  // occluder that already shadows part of the lamp.
  Scene scene = scenes::squareEmitterOverFloor(0.25, 2.0, 3.0, 3.0);
  scenes::addQuad(scene, {-0.3, 1.5, -0.3}, {-0.3, 1.5, 0.0}, {0.0, 1.5, 0.0}, {0.0, 1.5, -0.3}, 0); // a static blind
  const EmbreeScene embree(scene);
  const EmitterLights lights(scene);
  ObjectTransform t;
  t.translation = {0.1, 1.0, 0.1};
  t.scale = 0.4;
  const DynamicObject cube(makeCube(), "cube", t);
  int shadowed = 0;
  for (double x = -1.0; x <= 1.0; x += 0.125)
    for (double z : {-0.4, 0.1, 0.5}) {
      const glm::dvec3 p(x, 0.0, z), up(0, 1, 0);
      const EmitterLights::Direct d = lights.irradiance(embree, &cube, p, up, 16, 11);
      const glm::dvec3 change = lights.change(embree, cube, p, up, 16, 11);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(change[c], d.withObject[c] - d.withoutObject[c], 1e-12) << x << "," << z;
      if (change.x < 0.0) ++shadowed;
    }
  EXPECT_GT(shadowed, 5); // the comparison saw the shadow, not only zeros
}
