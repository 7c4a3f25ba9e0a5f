#include "object/shading.h"

#include "field/emitters.h"
#include "util/error.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace vlf;
using namespace vlf::fields;

namespace {

ObjectShadingSettings withMode(ObjectShadingMode mode) {
  ObjectShadingSettings s;
  s.mode = mode;
  return s;
}

// Two unit quads facing each other across `gap`, fronts inwards, reflectance rho.
Scene facingQuads(double gap, double rho) {
  Scene s;
  s.materials.push_back({"grey", glm::dvec3(rho), glm::dvec3(0.0)});
  const double h = gap / 2;
  scenes::addQuad(s, {-0.5, -h, -0.5}, {-0.5, -h, 0.5}, {0.5, -h, 0.5}, {0.5, -h, -0.5}, 0); // normal +y
  scenes::addQuad(s, {-0.5, h, -0.5}, {0.5, h, -0.5}, {0.5, h, 0.5}, {-0.5, h, 0.5}, 0);     // normal -y
  return s;
}

// The white furnace of side 3 (Le = 1, rho = 0.5: radiance 2 everywhere) with its field.
struct Furnace {
  Scene scene = scenes::furnaceBox(0.5, 1.0, 3.0);
  LightField field = build(scene, parameters(300, 64, 0.5));
  EmbreeScene embree{scene};
  ObjectShading shading{scene, field, embree};
};

const Furnace& furnace() {
  static const Furnace f;
  return f;
}

} // namespace

// The table itself is tested in tests/util/test_names.cpp.
TEST(ObjectShading, NamesEveryModeByItsOptionValue) {
  try {
    parseObjectShading("fancy");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "shadingMode");
  }
  EXPECT_STREQ(toString(ObjectShadingMode::Simple), "simple");
  EXPECT_STREQ(toString(ObjectShadingMode::Advanced), "advanced");
  EXPECT_EQ(parseObjectShading("full"), ObjectShadingMode::Full);
  EXPECT_EQ(parseObjectShading("field"), ObjectShadingMode::Field);
}

TEST(ObjectShading, GreyObjectInTheWhiteFurnaceReceivesTwoPiAndReflectsOne) {
  // The walls keep radiance 2 (the field is not updated for the object): a
  // grey (rho 0.5) object receives E = pi * 2 on every side it shows and
  // sends L = rho E / pi = 1, in every mode that reads the field.
  const Furnace& f = furnace();
  const DynamicObject sphere(makeSphere(3), "sphere", at({1.5, 1.5, 1.5}, 0.5), glm::dvec3(0.5));
  const DynamicObject quads(facingQuads(0.5, 0.5), "quads", at({1.5, 1.5, 1.5}));
  for (ObjectShadingMode mode : {ObjectShadingMode::Advanced, ObjectShadingMode::Full})
    for (const DynamicObject* object : {&sphere, &quads}) {
      const ObjectLighting lighting = f.shading.shade(*object, withMode(mode));
      for (std::size_t s = 0; s < object->sampleCount(); ++s)
        for (int side = 0; side < object->sides(); ++side) {
          const std::size_t x = 2 * s + side;
          // The quads' inner sides see each other (full): skip those, a later test covers them.
          if (object == &quads && side == Front && mode == ObjectShadingMode::Full) continue;
          EXPECT_NEAR(lighting.irradiance[x].x / (2.0 * std::numbers::pi), 1.0, 0.01) << toString(mode) << " " << s;
          EXPECT_NEAR(lighting.radiance[x].y, 1.0, 0.01) << toString(mode) << " " << s;
        }
    }
}

TEST(ObjectShading, FullModeSeesTheObjectInItsCavityAsABruteForceGatherDoes) {
  // The quads' inner sides see each other: full mode must bring the other
  // quad's radiance (below the walls' 2) where advanced reads the walls
  // through it. Reference: a Monte Carlo gather at each inner sample,
  // cosine-distributed rays traced against the object, the field's radiance
  // along the nearest direction where they miss it.
  const Furnace& f = furnace();
  const DynamicObject quads(facingQuads(0.5, 0.5), "quads", at({1.5, 1.5, 1.5}));
  // Every wall of the furnace is a light, and the other quad hides part of
  // each from a cavity sample: the visible fractions need many shadow rays.
  ObjectShadingSettings settings = withMode(ObjectShadingMode::Full);
  settings.lightSamples = 256;
  const ObjectLighting full = f.shading.shade(quads, settings);
  const ObjectLighting advanced = f.shading.shade(quads, withMode(ObjectShadingMode::Advanced));
  EXPECT_GT(full.bounces, 2);
  const FieldGather field(f.scene, f.field);
  const int rays = 4000;
  double worst = 0.0;
  for (std::size_t s = 0; s < quads.sampleCount(); ++s) {
    const std::size_t inner = 2 * s + Front;
    EXPECT_LT(full.irradiance[inner].x, 0.9 * advanced.irradiance[inner].x) << s;
    const glm::dvec3 x = quads.samplePosition(s), n = quads.sampleNormal(s);
    const glm::dvec3 a = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(a, n)), v = glm::cross(n, u);
    double sum = 0.0;
    for (int k = 0; k < rays; ++k) {
      const double r = std::sqrt(unitFromHash(hashMix(s, 2 * k))), phi = 2 * std::numbers::pi * unitFromHash(hashMix(s, 2 * k + 1));
      const glm::dvec3 w = r * std::cos(phi) * u + r * std::sin(phi) * v + std::sqrt(1 - r * r) * n;
      const auto hit = quads.embree().intersect(x, w, 1e-6, 1e30);
      if (hit) {
        const Side seen = glm::dot(quads.mesh().normal(hit->triangle), -w) >= 0.0 ? Front : Back;
        sum += full.radianceAt(quads, hit->triangle, hit->u, hit->v, seen).x;
      } else {
        sum += field.incoming(x, f.field.directions.nearest(-w)).x;
      }
    }
    const double reference = std::numbers::pi * sum / rays;
    worst = std::max(worst, std::abs(full.irradiance[inner].x / reference - 1.0));
    EXPECT_NEAR(full.irradiance[inner].x / reference, 1.0, 0.03) << s;
  }
  std::cout << "full vs Monte Carlo in the cavity: worst " << worst << "\n";
}

TEST(ObjectShading, SimpleModeTakesTheEmittersAsUnshadowedPointLights) {
  // A small lamp (half side 0.05, Le 10) at height 3, a static plate at
  // height 2 shadowing the sphere below it: simple mode ignores the plate,
  // full mode does not.
  Scene scene = scenes::squareEmitterOverFloor(0.05, 3.0, 10.0, 2.0);
  scene.materials.push_back({"plate", glm::dvec3(0.5), glm::dvec3(0.0)});
  scenes::addQuad(scene, {-0.3, 2, -0.3}, {-0.3, 2, 0.3}, {0.3, 2, 0.3}, {0.3, 2, -0.3}, 2);
  const LightField field = build(scene, parameters(300, 64, 0.5));
  const EmbreeScene embree(scene);
  const ObjectShading shading(scene, field, embree);
  const DynamicObject sphere(makeSphere(3), "sphere", at({0, 1, 0}, 0.3));
  const ObjectLighting simple = shading.shade(sphere, withMode(ObjectShadingMode::Simple));
  const ObjectLighting full = shading.shade(sphere, withMode(ObjectShadingMode::Full));
  const EmbreeScene open(scenes::squareEmitterOverFloor(0.05, 3.0, 10.0, 2.0));
  for (std::size_t s = 0; s < sphere.sampleCount(); ++s) {
    const glm::dvec3 x = sphere.samplePosition(s), n = sphere.sampleNormal(s);
    EXPECT_EQ(simple.directIrradiance[2 * s], simple.irradiance[2 * s]);
    // Under the plate's umbra the full mode's direct light is gone.
    if (x.y > 1.2) {
      EXPECT_EQ(full.directIrradiance[2 * s], glm::dvec3(0.0)) << s;
    }
    // Far from the lamp (r / half side > 30), a point light is the lamp:
    // Lambert's exact value without the plate, to (s / r)^2, where the lamp
    // stands clear of the horizon.
    const glm::dvec3 toLamp = glm::normalize(glm::dvec3(0, 3, 0) - x);
    const glm::dvec3 exact = shading.lights().irradiance(open, nullptr, x, n, 1, 0).withoutObject;
    if (glm::dot(n, toLamp) > 0.1) {
      EXPECT_NEAR(simple.irradiance[2 * s].x, exact.x, 2e-3 * exact.x) << s;
    } else if (glm::dot(n, toLamp) < -0.1) {
      EXPECT_EQ(simple.irradiance[2 * s], glm::dvec3(0.0)) << s;
    }
  }
}

TEST(ObjectShading, ResultsDoNotDependOnTheThreadCount) {
  const Furnace& f = furnace();
  const DynamicObject quads(facingQuads(0.5, 0.5), "quads", at({1.4, 1.5, 1.6}));
  ObjectLighting one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = f.shading.shade(quads, withMode(ObjectShadingMode::Full));
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = f.shading.shade(quads, withMode(ObjectShadingMode::Full));
  }
  EXPECT_EQ(one.irradiance, two.irradiance);
  EXPECT_EQ(one.bounces, two.bounces);
}
