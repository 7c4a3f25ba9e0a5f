#include "object/shader.h"

#include "field/emitters.h"
#include "geometry/obj_loader.h"
#include "object/placement.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"
#include "render/renderer.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <limits>
#include <memory>

using namespace vlf;
using namespace vlf::fields;

namespace {

// The Cornell box at draft quality with a grey sphere on the floor, front right,
// everything an image of it needs.
struct CornellWithSphere {
  Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  LightField field;
  std::unique_ptr<EmbreeScene> embree;
  std::unique_ptr<FieldShading> fieldShading;
  std::unique_ptr<ObjectShading> objectShading;
  std::unique_ptr<DynamicObject> sphere;
  ObjectLighting lighting;
  std::unique_ptr<ObjectInfluence> influence;
  ElementChanges changes;
  Scene combined;
  std::unique_ptr<EmbreeScene> combinedEmbree;
  std::unique_ptr<ObjectShader> shader;

  CornellWithSphere() {
    field = fields::build(scene, FieldParameters::preset(Quality::Draft, scene));
    embree = std::make_unique<EmbreeScene>(scene);
    fieldShading = std::make_unique<FieldShading>(scene, field);
    objectShading = std::make_unique<ObjectShading>(scene, field, *embree);
    ObjectTransform t;
    t.scale = 80.0;
    t.translation = {420, 100, 150};
    sphere = std::make_unique<DynamicObject>(makeSphere(3), "sphere", t, glm::dvec3(0.5));
    lighting = objectShading->shade(*sphere, ObjectShadingSettings{.mode = ObjectShadingMode::Full});
    influence = std::make_unique<ObjectInfluence>(*objectShading, *sphere, lighting,
                                                 ObjectShadowSettings{.mode = ObjectShadowMode::Soft});
    changes = influence->elementChanges();
    combined = placeObject(scene, *sphere);
    combinedEmbree = std::make_unique<EmbreeScene>(combined);
    shader = std::make_unique<ObjectShader>(scene, *fieldShading, field, *sphere, lighting, *influence, changes);
  }

  SurfacePoint hit(const glm::dvec3& origin, const glm::dvec3& direction) const {
    const auto h = combinedEmbree->intersect(origin, glm::normalize(direction), 0.0, std::numeric_limits<double>::infinity());
    EXPECT_TRUE(h.has_value());
    const glm::dvec3 p = (1 - h->u - h->v) * combined.vertex(h->triangle, 0) + h->u * combined.vertex(h->triangle, 1) +
                         h->v * combined.vertex(h->triangle, 2);
    return {h->triangle, h->u, h->v, p};
  }
};

const CornellWithSphere& cornell() {
  static const CornellWithSphere c;
  return c;
}

Camera camera(int size) {
  Camera c;
  c.eye = {278, 273, -800};
  c.at = {278, 273, 0};
  c.fovDegrees = 39.3077;
  c.width = c.height = size;
  return c;
}

} // namespace

TEST(ObjectShader, OnTheObjectHybridShadingTakesEachFacetsOwnDirectLight) {
  // A coarse grey sphere under a square lamp, nothing else that reflects: all
  // the sphere's light is direct, so at a point of its upper half the radiance
  // is rho / pi times Lambert's irradiance for that facet's own normal (the
  // lights are exact where nothing occludes). The samples' smooth normals
  // would give a value between the neighbouring facets'.
  const Scene scene = scenes::squareEmitterOverFloor(0.5, 2.0, 1.0, 2.0);
  const LightField field = build(scene, parameters(192, 32, 0.25, 1e-4));
  const EmbreeScene embree(scene);
  const FieldShading fieldShading(scene, field);
  const ObjectShading objectShading(scene, field, embree);
  const FieldCoupling coupling(objectShading);
  ObjectTransform t;
  t.scale = 0.4;
  t.translation = {0, 1, 0};
  const DynamicObject sphere(makeSphere(1), "sphere", t, glm::dvec3(0.5));
  const ObjectPlacement placement = placeObjectInField(coupling, sphere, {}, {});
  const ObjectInfluence influence(objectShading, sphere, placement.lighting, {});
  const ObjectShader shader(scene, fieldShading, field, sphere, placement.lighting, influence, placement.changes);
  const Scene combined = placeObject(scene, sphere);
  const EmbreeScene combinedEmbree(combined);
  const Emitters emitters(scene);

  double largestFacetEffect = 0.0;
  for (const glm::dvec2 xz : {glm::dvec2(0.0, 0.0), glm::dvec2(0.13, 0.05), glm::dvec2(-0.2, 0.11), glm::dvec2(0.07, -0.27)}) {
    const glm::dvec3 origin(xz.x, 1.5, xz.y);
    const auto h = combinedEmbree.intersect(origin, {0, -1, 0}, 0.0, std::numeric_limits<double>::infinity());
    ASSERT_TRUE(h.has_value());
    ASSERT_GE(h->triangle, scene.triangleCount());
    const glm::dvec3 p = origin + h->t * glm::dvec3(0, -1, 0);
    const std::uint32_t facet = h->triangle - std::uint32_t(scene.triangleCount());
    SampleRandom random(7, 8);
    const glm::dvec3 L = shader.radiance(combinedEmbree, {h->triangle, h->u, h->v, p}, {0, 1, 0}, {}, random);
    const double expected = 0.5 / std::numbers::pi * emitters.unoccludedIrradiance(p, sphere.triangleNormal(facet)).x;
    EXPECT_NEAR(L.x, expected, 1e-3 * expected) << "at x, z = " << xz.x << ", " << xz.y;
    const double smooth = placement.lighting.radianceAt(sphere, facet, h->u, h->v, Front).x;
    largestFacetEffect = std::max(largestFacetEffect, std::abs(smooth - expected) / expected);
  }
  // The check above tells facets from smooth normals by a wide margin.
  EXPECT_GT(largestFacetEffect, 0.02);
}

TEST(ObjectShader, TheFloorUnderTheSphereIsDarkerThanWithoutIt) {
  const CornellWithSphere& c = cornell();
  // Straight below the sphere, and far from it.
  for (const auto& [x, z, darker] : {std::tuple{420.0, 150.0, true}, std::tuple{60.0, 520.0, false}}) {
    const SurfacePoint p = c.hit({x, 10, z}, {0, -1, 0});
    ASSERT_LT(p.triangle, c.scene.triangleCount());
    ShadingSettings settings;
    settings.lightSamples = 64;
    SampleRandom a(3, 4), b(3, 4);
    const glm::dvec3 with = c.shader->radiance(*c.combinedEmbree, p, {0, 1, 0}, settings, a);
    const glm::dvec3 without = c.fieldShading->radiance(*c.embree, p, {0, 1, 0}, settings, b);
    if (darker) {
      EXPECT_LT(with.y, 0.5 * without.y);
    } else {
      EXPECT_NEAR(with.y, without.y, 0.05 * without.y);
    }
  }
}

TEST(ObjectShader, ElementModesAddTheRadianceChangeInterpolatedAcrossElements) {
  // The change is read as the static radiance is, from the welded lattice
  // vertices, so it shows no element blocks.
  const CornellWithSphere& c = cornell();
  const SurfacePoint p = c.hit({420, 10, 150}, {0, -1, 0});
  ShadingSettings settings;
  settings.mode = FieldMode::Elements;
  SampleRandom a(5, 6), b(5, 6);
  const glm::dvec3 change = c.fieldShading->interpolate(c.fieldShading->smoothed(c.changes.radiance), p, Front);
  EXPECT_EQ(c.shader->radiance(*c.combinedEmbree, p, {0, 1, 0}, settings, a),
            c.fieldShading->radiance(*c.embree, p, {0, 1, 0}, settings, b) + change);
  EXPECT_LT(change.y, 0.0);
}

TEST(ObjectShader, ImagesDoNotDependOnTheThreadCount) {
  const CornellWithSphere& c = cornell();
  RenderOptions options;
  options.samplesPerPixel = 2;
  options.quiet = true;
  Image one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = render(c.combined, *c.combinedEmbree, *c.shader, camera(24), options);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = render(c.combined, *c.combinedEmbree, *c.shader, camera(24), options);
  }
  EXPECT_EQ(one.pixels, two.pixels);
}
