#include "object/shadows.h"

#include "util/error.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <memory>
#include <numbers>

using namespace vlf;
using namespace vlf::fields;

namespace {

// A static scene with its field and the object-side machinery, and one object in it.
struct Placed : Statics {
  std::unique_ptr<DynamicObject> object;
  ObjectLighting lighting;

  Placed(Scene s, double elementSize, DynamicObject o)
      : Statics(std::move(s), parameters(300, 64, elementSize)), object(std::make_unique<DynamicObject>(std::move(o))),
        lighting(shading->shade(*object, ObjectShadingSettings{.mode = ObjectShadingMode::Full})) {}

  ObjectInfluence influence(ObjectShadowMode mode, int lightSamples = 16) const {
    ObjectShadowSettings s;
    s.mode = mode;
    s.lightSamples = lightSamples;
    return ObjectInfluence(*shading, *object, lighting, s);
  }
};

// Emitter of half side 0.25 at height 2 facing down over a floor of half side
// 3; a cube of side 0.4 centred at height 1 (faces at y = 0.8 and 1.2).
constexpr double lampHalf = 0.25, lampHeight = 2.0, cubeHalf = 0.2, cubeBottom = 0.8, cubeTop = 1.2;

const Placed& cubeOverFloor() {
  static const Placed s(scenes::squareEmitterOverFloor(lampHalf, lampHeight, 1.0, 3.0), 0.25,
                       DynamicObject(makeCube(), "cube", at({0, 1, 0}, 2 * cubeHalf)));
  return s;
}

} // namespace

// The table itself is tested in tests/util/test_names.cpp.
TEST(ObjectShadows, NamesEveryModeByItsOptionValue) {
  for (ObjectShadowMode m : {ObjectShadowMode::None, ObjectShadowMode::Hard, ObjectShadowMode::Soft,
                             ObjectShadowMode::Full, ObjectShadowMode::Field})
    EXPECT_EQ(parseObjectShadows(toString(m)), m);
  EXPECT_STREQ(toString(ObjectShadowMode::Soft), "soft");
  try {
    parseObjectShadows("dark");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "shadowMode");
  }
}

TEST(ObjectShadows, HardShadowIsTheCubeProjectedFromTheLampCentre) {
  // Projected from (0, 2, 0) onto the floor, the top face's corners land at
  // +-0.2 * 2 / (2 - 1.2) = +-0.5 and the bottom's inside them: the shadow is
  // the square |x|, |z| <= 0.5.
  const Placed& s = cubeOverFloor();
  const ObjectInfluence hard = s.influence(ObjectShadowMode::Hard);
  const double edge = cubeHalf * lampHeight / (lampHeight - cubeTop);
  const glm::dvec3 up(0, 1, 0);
  int inside = 0, outside = 0;
  for (double x = -1.0; x <= 1.0; x += 0.05)
    for (double z = -1.0; z <= 1.0; z += 0.05) {
      const double extent = std::max(std::abs(x), std::abs(z));
      if (std::abs(extent - edge) < 0.01) continue;
      const EmitterLights::Direct d = hard.directIrradiance({x, 0, z}, up, 1);
      ASSERT_GT(d.withoutObject.x, 0.0);
      if (extent < edge) {
        EXPECT_EQ(d.withObject, glm::dvec3(0.0)) << x << " " << z;
        ++inside;
      } else {
        EXPECT_EQ(d.withObject, d.withoutObject) << x << " " << z;
        ++outside;
      }
    }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 1000);
}

TEST(ObjectShadows, SoftPenumbraSpansWhatSimilarTrianglesSay) {
  // Along z = 0, a floor point at x > 0 is in the umbra while the ray to the
  // lamp's near edge (x = +s) still enters the cube's side below its bottom
  // edge: x <= (c - s k_b) / (1 - k_b), k_b = y_bottom / h. It is fully lit once
  // the ray to the far edge (x = -s) clears the top edge: x >= (c + s k_t) /
  // (1 - k_t), k_t = y_top / h. (In z, the cube is wider than the lamp's cone.)
  const Placed& s = cubeOverFloor();
  const ObjectInfluence soft = s.influence(ObjectShadowMode::Soft, 256);
  const double kb = cubeBottom / lampHeight, kt = cubeTop / lampHeight;
  const double umbra = (cubeHalf - lampHalf * kb) / (1 - kb), lit = (cubeHalf + lampHalf * kt) / (1 - kt);
  const double tolerance = 0.02; // the shadow rays resolve the lamp to about 1/16 of its side
  const glm::dvec3 up(0, 1, 0);
  double previous = -1.0;
  for (double x = 0.0; x <= 1.2; x += 0.01) {
    const EmitterLights::Direct d = soft.directIrradiance({x, 0, 0}, up, 3);
    const double visible = d.withObject.x / d.withoutObject.x;
    if (x < umbra - tolerance) EXPECT_EQ(visible, 0.0) << x;
    else if (x > lit + tolerance) EXPECT_EQ(visible, 1.0) << x;
    else if (x > umbra + tolerance && x < lit - tolerance) {
      EXPECT_GT(visible, 0.0) << x;
      EXPECT_LT(visible, 1.0) << x;
    }
    // The same shadow rays everywhere (one seed): the visible part only grows outwards.
    EXPECT_GE(visible, previous - 0.02) << x;
    previous = visible;
  }
}

TEST(ObjectShadows, NothingIsShadowedBehindTheLamp) {
  // A lamp facing up at height 1 lights a ceiling at height 2; the cube sits
  // below the lamp, in its dark. A shadow map from the lamp's centre would
  // project the cube's shadow backwards onto the ceiling; the segment from a
  // ceiling point to the centre ends there and meets nothing.
  Scene scene;
  scene.materials.push_back({"grey", glm::dvec3(0.5), glm::dvec3(0.0)});
  scene.materials.push_back({"lamp", glm::dvec3(0.0), glm::dvec3(1.0)});
  scenes::addQuad(scene, {-2, 0, -2}, {-2, 0, 2}, {2, 0, 2}, {2, 0, -2}, 0);                 // floor, normal +y
  scenes::addQuad(scene, {-2, 2, -2}, {2, 2, -2}, {2, 2, 2}, {-2, 2, 2}, 0);                 // ceiling, normal -y
  scenes::addQuad(scene, {-0.25, 1, -0.25}, {-0.25, 1, 0.25}, {0.25, 1, 0.25}, {0.25, 1, -0.25}, 1); // lamp, normal +y
  const Placed s(scene, 0.5, DynamicObject(makeCube(), "cube", at({0, 0.5, 0}, 0.3)));
  const glm::dvec3 down(0, -1, 0);
  for (ObjectShadowMode mode : {ObjectShadowMode::Hard, ObjectShadowMode::Soft, ObjectShadowMode::Full}) {
    const ObjectInfluence influence = s.influence(mode);
    for (double x = -0.3; x <= 0.3; x += 0.1) {
      const glm::dvec3 ceiling(x, 2, 0.05);
      const EmitterLights::Direct d = influence.directIrradiance(ceiling, down, 5);
      EXPECT_GT(d.withoutObject.x, 0.0);
      EXPECT_EQ(d.withObject, d.withoutObject) << toString(mode) << " " << x;
      EXPECT_EQ(influence.directChange(ceiling, down, 5), glm::dvec3(0.0));
    }
  }
}

TEST(ObjectShadows, NoShadowPiercesAStaticOccluder) {
  // A static plate (half side 0.6) at height 1 under the lamp puts the floor
  // around the centre in its umbra, |x|, |z| < (0.6 - 0.25 / 2) / (1 / 2) =
  // 0.95; the cube hangs between plate and lamp. Floor points in the plate's
  // umbra keep their light (none) and their radiance; the plate's top gets
  // the cube's shadow.
  Scene scene = scenes::squareEmitterOverFloor(lampHalf, lampHeight, 1.0, 3.0);
  scene.materials[0].reflectance = glm::dvec3(0.5); // a grey floor, so that radiance changes would show
  scene.materials.push_back({"plate", glm::dvec3(0.5), glm::dvec3(0.0)});
  scenes::addQuad(scene, {-0.6, 1, -0.6}, {-0.6, 1, 0.6}, {0.6, 1, 0.6}, {0.6, 1, -0.6}, 2); // normal +y
  const Placed s(scene, 0.25, DynamicObject(makeCube(), "cube", at({0, 1.5, 0}, 0.3)));
  const EmbreeScene& embree = *s.embree;
  const glm::dvec3 up(0, 1, 0);
  for (ObjectShadowMode mode : {ObjectShadowMode::Hard, ObjectShadowMode::Soft}) {
    const ObjectInfluence influence = s.influence(mode);
    for (double x = -0.8; x <= 0.8; x += 0.1)
      for (double z = -0.8; z <= 0.8; z += 0.2) {
        const EmitterLights::Direct d = influence.directIrradiance({x, 0, z}, up, 9);
        EXPECT_EQ(d.withoutObject, glm::dvec3(0.0)) << x << " " << z;
        EXPECT_EQ(d.withObject, glm::dvec3(0.0)) << x << " " << z;
        const auto hit = embree.intersect({x, 0.5, z}, {0, -1, 0}, 0.0, 1.0);
        ASSERT_TRUE(hit.has_value());
        const SurfacePoint floor{hit->triangle, hit->u, hit->v, {x, 0, z}};
        EXPECT_EQ(influence.radianceChange(floor, {0, 1, 0}, 9), glm::dvec3(0.0)) << toString(mode);
      }
    // On the plate right under the cube, its shadow.
    const EmitterLights::Direct top = influence.directIrradiance({0, 1, 0}, up, 9);
    EXPECT_GT(top.withoutObject.x, 0.0);
    EXPECT_EQ(top.withObject, glm::dvec3(0.0)) << toString(mode);
  }
}

TEST(ObjectShadows, FullModeTradesTheFieldsLightForTheObjectsNearASphereInTheFurnace) {
  // In the white furnace (walls radiance 2 = Le 1 + reflected 1) a sphere of
  // radius R and reflectance rho receives 2 pi and sends L = 2 rho. A wall
  // point at distance d from its centre, the sphere at angle theta from its
  // normal, sees it over the view factor F = cos(theta) (R / d)^2. The sphere
  // takes the walls' light from there: direct change -pi F Le, indirect
  // change pi F (L - 1).
  const double R = 0.4, rho = 0.25;
  const Placed s(scenes::furnaceBox(0.5, 1.0, 3.0), 0.5,
                DynamicObject(makeSphere(3), "sphere", at({1.5, 1.1, 1.5}, R), glm::dvec3(rho)));
  ObjectShadowSettings settings;
  settings.mode = ObjectShadowMode::Full;
  settings.lightSamples = 256;
  settings.stride = 1;
  settings.objectRays = 16;
  const ObjectInfluence full(*s.shading, *s.object, s.lighting, settings);
  const glm::dvec3 up(0, 1, 0);
  for (const glm::dvec3 x : {glm::dvec3(1.5, 0, 1.5), glm::dvec3(1.1, 0, 1.7), glm::dvec3(2.2, 0, 1.2)}) {
    const glm::dvec3 toCentre = s.object->centre() - x;
    const double d = glm::length(toCentre);
    // A tessellated sphere: the view factor of the polyhedron, by its projected area.
    const double F = glm::dot(up, toCentre) / d * (R * R) / (d * d);
    const glm::dvec3 direct = full.directChange(x, up, 11), indirect = full.indirectChange(x, up);
    EXPECT_NEAR(direct.x / (-std::numbers::pi * F * 1.0), 1.0, 0.03) << x.x << " " << x.z;
    // The sphere spans about ten of the 300 directions: their cells alias its outline by a few percent.
    EXPECT_NEAR(indirect.x / (std::numbers::pi * F * (2.0 * rho - 1.0)), 1.0, 0.06) << x.x << " " << x.z;
  }
}

TEST(ObjectShadows, ElementChangesSkipWhatTheObjectCannotReach) {
  const Placed& s = cubeOverFloor();
  const ObjectInfluence full = s.influence(ObjectShadowMode::Full);
  const ElementChanges changes = full.elementChanges();
  const std::size_t sides = 2 * s.field.elements.size();
  ASSERT_EQ(changes.directIrradiance.size(), sides);
  EXPECT_EQ(changes.evaluated + changes.skipped, sides);
  // The floor's back and the lamp's top face away from the cube.
  EXPECT_GT(changes.skipped, s.field.elements.size() / 2);
  // The shadow under the cube darkens the floor elements there.
  for (std::uint32_t e = 0; e < s.field.elements.size(); ++e) {
    if (s.field.elements.parent(e) >= 2) continue; // the floor's two triangles
    const glm::dvec3 c = s.field.elements.centroid(s.scene, e);
    const double extent = std::max(std::abs(c.x), std::abs(c.z));
    if (extent < 0.1) {
      EXPECT_LT(changes.directIrradiance[sideIndex(e, Front)].x, 0.0);
    } else if (extent > 1.2) {
      EXPECT_EQ(changes.directIrradiance[sideIndex(e, Front)].x, 0.0);
    }
    EXPECT_EQ(changes.directIrradiance[sideIndex(e, Back)], glm::dvec3(0.0));
  }
}

TEST(ObjectShadows, ElementChangesDoNotDependOnTheThreadCount) {
  const Placed& s = cubeOverFloor();
  const ObjectInfluence full = s.influence(ObjectShadowMode::Full);
  ElementChanges one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = full.elementChanges();
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = full.elementChanges();
  }
  EXPECT_EQ(one.directIrradiance, two.directIrradiance);
  EXPECT_EQ(one.indirectIrradiance, two.indirectIrradiance);
}

TEST(ObjectShadows, FullShadingSeesItsOwnShadowOnTheFloor) {
  // A cube just above a grey floor under a lamp: the floor beneath it is in
  // its shadow, so its underside, lit by that floor, must come out darker
  // with the scene's response folded back; its top, which sees the lamp, not.
  Scene scene = scenes::squareEmitterOverFloor(lampHalf, lampHeight, 1.0, 3.0);
  scene.materials[0].reflectance = glm::dvec3(0.5);
  const Placed s(std::move(scene), 0.1, DynamicObject(makeCube(), "cube", at({0, 0.25, 0}, 0.4)));
  ObjectShadowSettings shadows;
  shadows.mode = ObjectShadowMode::Soft;
  const ObjectLighting plain = s.shading->shade(*s.object, ObjectShadingSettings{.mode = ObjectShadingMode::Full});
  const ObjectLighting responded = shadeWithSceneResponse(*s.shading, *s.object, ObjectShadingSettings{.mode = ObjectShadingMode::Full}, shadows);
  double plainBottom = 0.0, respondedBottom = 0.0, plainTop = 0.0, respondedTop = 0.0;
  for (std::size_t k = 0; k < s.object->sampleCount(); ++k) {
    const double ny = s.object->sampleNormal(k).y;
    if (ny < -0.99) {
      plainBottom += plain.irradiance[2 * k].x;
      respondedBottom += responded.irradiance[2 * k].x;
    } else if (ny > 0.99) {
      plainTop += plain.irradiance[2 * k].x;
      respondedTop += responded.irradiance[2 * k].x;
    }
  }
  ASSERT_GT(plainBottom, 0.0);
  EXPECT_GT(respondedBottom, 0.0);
  EXPECT_LT(respondedBottom, 0.7 * plainBottom);
  EXPECT_NEAR(respondedTop, plainTop, 0.01 * plainTop);
  // Without shadows there is no response to fold back.
  shadows.mode = ObjectShadowMode::None;
  EXPECT_EQ(shadeWithSceneResponse(*s.shading, *s.object, ObjectShadingSettings{.mode = ObjectShadingMode::Full}, shadows).irradiance, plain.irradiance);
}
