#include "render/path_tracer.h"

#include "util/error.h"
#include "render/image_metrics.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

using namespace vlf;

namespace {

ReferenceImage trace(const Scene& scene, const Camera& camera, int spp, std::uint32_t seed = 0, int minBounces = 3) {
  PathTracerOptions options;
  options.samplesPerPixel = spp;
  options.seed = seed;
  options.minBounces = minBounces;
  options.quiet = true;
  return pathTrace(scene, camera, options);
}

// Mean of channel c over the image and the standard error of that mean, from
// the per-pixel variances (the pixels are independent estimates).
struct Estimate {
  double mean, standardError;
};
Estimate imageMean(const ReferenceImage& r, int c) {
  double sum = 0.0, variance = 0.0;
  for (std::size_t i = 0; i < r.radiance.pixels.size(); ++i) {
    sum += r.radiance.pixels[i][c];
    variance += r.variance.pixels[i][c];
  }
  const double n = double(r.radiance.pixels.size());
  return {sum / n, std::sqrt(variance) / n};
}

Camera insideFurnace() {
  Camera c;
  c.eye = {0.5, 0.5, 0.5};
  c.at = {0.5, 0.5, 1.0};
  c.fovDegrees = 90.0;
  c.width = c.height = 16;
  return c;
}

} // namespace

TEST(PathTracer, FurnaceIsTwoWithinItsConfidenceInterval) {
  // Emission 1 and albedo 0.5 everywhere in a closed box: L = 1 / (1 - 0.5).
  const ReferenceImage r = trace(scenes::furnaceBox(0.5, 1.0), insideFurnace(), 64);
  ASSERT_TRUE(allFinite(r.radiance) && allFinite(r.variance));
  for (int c = 0; c < 3; ++c) {
    const Estimate e = imageMean(r, c);
    EXPECT_GT(e.standardError, 0.0);
    EXPECT_LT(e.standardError, 0.01); // the interval is informative
    EXPECT_NEAR(e.mean, 2.0, 4.0 * e.standardError) << "channel " << c;
  }
  // Pixel by pixel too: under 2% of them outside 4 of their own standard
  // deviations (t with 15 degrees of freedom: 0.1% expected).
  int outside = 0;
  for (std::size_t i = 0; i < r.radiance.pixels.size(); ++i)
    if (std::abs(r.radiance.pixels[i].x - 2.0) > 4.0 * std::sqrt(r.variance.pixels[i].x)) ++outside;
  EXPECT_LE(outside, int(r.radiance.pixels.size() / 50));
}

TEST(PathTracer, RussianRouletteLeavesTheMeanUnchanged) {
  // Roulette from the first bounce on, or only after eight: the same expectation.
  const Scene scene = scenes::furnaceBox(0.8, 1.0); // L = 5, long paths
  const ReferenceImage early = trace(scene, insideFurnace(), 32, 1, 1), late = trace(scene, insideFurnace(), 32, 2, 8);
  for (int c = 0; c < 3; ++c) {
    const Estimate a = imageMean(early, c), b = imageMean(late, c);
    EXPECT_NEAR(a.mean, 5.0, 4.0 * a.standardError);
    EXPECT_NEAR(b.mean, 5.0, 4.0 * b.standardError);
  }
}

TEST(PathTracer, SquareEmitterFormFactor) {
  // A Lambertian floor (albedo 0.5) under a square emitter: L = rho E / pi, E
  // from the form factor. The emitter reflects nothing, so there is no second bounce.
  Scene scene = scenes::squareEmitterOverFloor(0.5, 1.0, 3.0, 4.0);
  scene.materials[0].reflectance = glm::dvec3(0.5);
  Camera camera;
  camera.eye = {0.0, 0.5, 0.0};
  camera.at = {0.0, 0.0, 0.0};
  camera.up = {0.0, 0.0, 1.0};
  camera.fovDegrees = 2.0; // the view covers +-0.009 around the centre, where E is flat to 1e-4
  camera.width = camera.height = 8;
  const ReferenceImage r = trace(scene, camera, 256);
  const double expected = 0.5 * scenes::squareEmitterIrradiance(0.5, 1.0, 3.0) / std::numbers::pi;
  const Estimate e = imageMean(r, 0);
  EXPECT_LT(e.standardError, 0.002 * expected);
  EXPECT_NEAR(e.mean, expected, 4.0 * e.standardError + 1e-4 * expected);
}

TEST(PathTracer, EmittersAreOneSidedAndTheBackgroundBlack) {
  // Seen from behind, the emitter is black (it reflects nothing), and so is
  // the sky around it.
  const Scene scene = scenes::squareEmitterOverFloor(0.5, 1.0, 3.0, 4.0);
  Camera camera;
  camera.eye = {0.0, 3.0, 0.0};
  camera.at = {0.0, 1.0, 0.0};
  camera.up = {0.0, 0.0, 1.0};
  camera.width = camera.height = 8;
  const ReferenceImage r = trace(scene, camera, 4);
  EXPECT_EQ(meanValue(r.radiance), 0.0);
  // From below, the front: exactly Le on every pixel that sees it.
  camera.eye = {0.0, 0.5, 0.0};
  camera.at = {0.0, 1.0, 0.0};
  camera.fovDegrees = 10.0;
  const ReferenceImage below = trace(scene, camera, 4);
  for (const glm::vec3& p : below.radiance.pixels) EXPECT_FLOAT_EQ(p.x, 3.0f);
}

TEST(PathTracer, VarianceMatchesTheSpreadOfIndependentRenders) {
  // The difference of two independent renders has variance va + vb, and the
  // variance estimates are unbiased: the mean of d^2 / (va + vb) is near 1
  // (not exactly: the ratio of two estimates, with 15 degrees of freedom each).
  Scene scene = scenes::squareEmitterOverFloor(0.5, 1.0, 3.0, 4.0);
  scene.materials[0].reflectance = glm::dvec3(0.5);
  Camera camera;
  camera.eye = {0.0, 0.8, -2.0};
  camera.at = {0.0, 0.0, 0.0};
  camera.width = camera.height = 24;
  const ReferenceImage a = trace(scene, camera, 32, 1), b = trace(scene, camera, 32, 2);
  double ratio = 0.0;
  int counted = 0;
  for (std::size_t i = 0; i < a.radiance.pixels.size(); ++i) {
    const double v = a.variance.pixels[i].x + b.variance.pixels[i].x;
    if (v <= 0.0) continue;
    const double d = a.radiance.pixels[i].x - b.radiance.pixels[i].x;
    ratio += d * d / v;
    ++counted;
  }
  ASSERT_GT(counted, 100);
  ratio /= counted;
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.3);
}

TEST(PathTracer, ImageDoesNotDependOnTheThreadCount) {
  const Scene scene = scenes::furnaceBox(0.5, 1.0);
  ReferenceImage one, two;
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = trace(scene, insideFurnace(), 8);
  }
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = trace(scene, insideFurnace(), 8);
  }
  EXPECT_EQ(one.radiance.pixels, two.radiance.pixels);
  EXPECT_EQ(one.variance.pixels, two.variance.pixels);
}

TEST(PathTracer, RefusesTooFewSamples) {
  EXPECT_THROW(trace(scenes::furnaceBox(0.5, 1.0), insideFurnace(), 1), InputError);
  PathTracerOptions options;
  options.minBounces = 0;
  EXPECT_THROW(options.validate(), InputError);
}
