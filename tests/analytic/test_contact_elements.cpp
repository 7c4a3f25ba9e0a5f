// Elements cut along contacts (issue #13) against the path tracer at the
// default preset: two rooms joined by a doorway in a wall thinner than an
// element, blocks standing on the floor in both, one against the wall. Without
// the cuts, floor elements running under the wall average the light of both
// rooms and the dark side's floor shows a bright strip along the wall.
#include "field/light_field.h"
#include "geometry/embree_scene.h"
#include "geometry/obj_loader.h"
#include "render/field_shading.h"
#include "render/image_metrics.h"
#include "render/path_tracer.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace vlf;

namespace {

constexpr int width = 96, height = 72;

struct Comparison {
  Image field;
  ReferenceImage truth;
};

Comparison compare(const Scene& scene, const Camera& camera) {
  BuildOptions quiet;
  quiet.quiet = true;
  const LightField field = buildLightField(scene, FieldParameters::preset(Quality::Default, scene), quiet);
  const EmbreeScene embree(scene);
  RenderOptions options;
  options.samplesPerPixel = 16;
  options.quiet = true;
  PathTracerOptions trace;
  trace.samplesPerPixel = 4096;
  trace.quiet = true;
  return {render(scene, embree, FieldShading(scene, field), camera, options), pathTrace(scene, camera, trace)};
}

// Mean radiance over the pixels whose centre sees the floor (y = 0) at
// x in [x0, x1].
struct StripMeans {
  double field = 0.0, truth = 0.0;
  int pixels = 0;
};

StripMeans floorStrip(const Scene& scene, const Camera& camera, const Comparison& c, double x0, double x1) {
  const EmbreeScene embree(scene);
  StripMeans m;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const glm::dvec3 d = camera.rayDirection(x + 0.5, y + 0.5);
      const auto hit = embree.intersect(camera.eye, d, 0.0, 1e30);
      if (!hit) continue;
      const glm::dvec3 p = camera.eye + hit->t * d;
      if (std::abs(p.y) > 1e-3 || p.x < x0 || p.x > x1) continue;
      const auto luminance = [](const glm::vec3& v) { return double(v.x + v.y + v.z) / 3.0; };
      m.field += luminance(c.field.at(x, y));
      m.truth += luminance(c.truth.radiance.at(x, y));
      ++m.pixels;
    }
  return m;
}

} // namespace

TEST(ContactElements, RoomsWithBlocksMatchThePathTracer) {
  const Scene scene = loadObj(VLF_DATA_DIR "/scenes/rooms-with-blocks.obj", true);
  // From room B's far corner: the dark side of the wall, its foot, the
  // doorway and both of room B's blocks.
  Camera camera;
  camera.eye = {1000, 300, 30};
  camera.at = {560, 60, 300};
  camera.fovDegrees = 70;
  camera.width = width;
  camera.height = height;
  const Comparison c = compare(scene, camera);
  const BlockError whole = blockError(c.truth.radiance, c.field);
  // Room B's floor within 60 mm of the wall's face at x = 520.
  const StripMeans strip = floorStrip(scene, camera, c, 520.0, 580.0);
  ASSERT_GT(strip.pixels, 40);
  const double stripError = std::abs(strip.field - strip.truth) / strip.truth;
  std::cout << "rooms with blocks: block error " << 100 * whole.relativeMeanError << "%, floor along the dark side "
            << 100 * stripError << "% off over " << strip.pixels << " pixels\n";
  EXPECT_LT(whole.relativeMeanError, 0.015);
  EXPECT_LT(stripError, 0.03);
}
