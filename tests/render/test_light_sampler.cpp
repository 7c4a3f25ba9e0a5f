#include "render/light_sampler.h"

#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vlf;

namespace {

const glm::dvec3 up(0, 1, 0);
const double s = 0.5, h = 0.5, Le = 3.0;

// The square emitter of squareEmitterOverFloor cut into 6 x 6 quads: 72
// triangles, more than Emitters::maxAnalyticTriangles, so the estimate is
// plain area sampling.
Scene tiledEmitter() {
  Scene scene;
  scene.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(Le)});
  const int n = 6;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x0 = -s + 2 * s * i / n, x1 = -s + 2 * s * (i + 1) / n;
      const double z0 = -s + 2 * s * j / n, z1 = -s + 2 * s * (j + 1) / n;
      scenes::addQuad(scene, {x0, h, z0}, {x1, h, z0}, {x1, h, z1}, {x0, h, z1}, 0); // faces -y
    }
  return scene;
}

// Mean and standard deviation of the mean of `pixels` estimates at x, each
// from its own pattern of `rays` rays.
struct Mean {
  double value, error;
};
Mean meanOverPixels(const LightSampler& light, const EmbreeScene& occluders, const glm::dvec3& x, int rays, int pixels) {
  double sum = 0.0, squares = 0.0;
  for (int p = 0; p < pixels; ++p) {
    const double e = light.irradiance(occluders, x, up, LightPattern{pcgHash(std::uint32_t(p)), 0}, rays).irradiance.x;
    sum += e;
    squares += e * e;
  }
  const double mean = sum / pixels;
  return {mean, std::sqrt(std::max(0.0, squares / pixels - mean * mean) / pixels)};
}

} // namespace

TEST(LightSampler, AreaSamplingIsUnbiasedOverPixels) {
  // Plain area sampling of an unoccluded quad light: the mean over many
  // pixels' patterns is Lambert's exact irradiance, within 4 standard
  // deviations of the mean.
  const Scene scene = tiledEmitter();
  const EmbreeScene embree(scene);
  const LightSampler light(scene);
  const glm::dvec3 x(0.2, 0.0, 0.1);
  const double exact = light.emitters().unoccludedIrradiance(x, up).x;
  for (int rays : {1, 4, 16}) {
    const Mean mean = meanOverPixels(light, embree, x, rays, 4096);
    EXPECT_GT(mean.error, 0.0);
    EXPECT_NEAR(mean.value, exact, 4.0 * mean.error) << rays << " rays";
  }
}

TEST(LightSampler, UnoccludedIsExactAndVisibleWithAnyCount) {
  const Scene scene = scenes::squareEmitterOverFloor(s, h, Le, 1.0);
  const EmbreeScene embree(scene);
  const LightSampler light(scene);
  const double expected = scenes::squareEmitterIrradiance(s, h, Le);
  for (int rays : {1, 3, 16}) {
    const LightSampler::Estimate e = light.irradiance(embree, {0, 0, 0}, up, LightPattern{7, 0}, rays);
    EXPECT_NEAR(e.irradiance.x, expected, 1e-9 * expected) << rays;
    EXPECT_EQ(e.visibility, Visibility::Visible) << rays;
  }
  // Above the emitter, behind its front: no light, no rays.
  const LightSampler::Estimate behind = light.irradiance(embree, {0, 2 * h, 0}, up, LightPattern{7, 0}, 16);
  EXPECT_EQ(behind.irradiance, glm::dvec3(0.0));
  EXPECT_EQ(behind.visibility, Visibility::Unlit);
}

TEST(LightSampler, APenumbraAveragesToTheVisibleIrradiance) {
  // From x, an opaque sheet at half the emitter's height hides the part of
  // the emitter beyond the line x = b: the visible irradiance is the exact
  // irradiance of the rest, [-s, b] x [-s, s]. The mean of the estimates
  // over many pixels' patterns is that within 4 standard deviations.
  const glm::dvec3 x(0.1, 0.0, -0.05);
  const double b = 0.15, edge = (x.x + b) / 2.0;
  Scene scene = scenes::squareEmitterOverFloor(s, h, Le, 1.0);
  scene.materials.push_back({"sheet", glm::dvec3(0.0), glm::dvec3(0.0)});
  const auto sheet = std::uint32_t(scene.materials.size() - 1);
  scenes::addQuad(scene, {edge, h / 2, -s}, {edge, h / 2, s}, {1.0, h / 2, s}, {1.0, h / 2, -s}, sheet);
  const EmbreeScene embree(scene);
  const LightSampler light(scene);
  Scene visiblePart;
  visiblePart.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(Le)});
  scenes::addQuad(visiblePart, {-s, h, -s}, {b, h, -s}, {b, h, s}, {-s, h, s}, 0);
  const double exact = Emitters(visiblePart).unoccludedIrradiance(x, up).x;
  ASSERT_LT(exact, 0.9 * light.emitters().unoccludedIrradiance(x, up).x);
  for (int rays : {4, 16}) {
    const Mean mean = meanOverPixels(light, embree, x, rays, 4096);
    EXPECT_GT(mean.error, 0.0);
    EXPECT_NEAR(mean.value, exact, 4.0 * mean.error) << rays << " rays";
  }
  EXPECT_EQ(light.irradiance(embree, x, up, LightPattern{1, 0}, 16).visibility, Visibility::Partial);
  // Far under the sheet, every ray is stopped.
  const LightSampler::Estimate dark = light.irradiance(embree, {0.8, 0.0, 0.0}, up, LightPattern{1, 0}, 16);
  EXPECT_EQ(dark.irradiance, glm::dvec3(0.0));
  EXPECT_EQ(dark.visibility, Visibility::Hidden);
}

TEST(LightSampler, AStratifiedPixelIsLessNoisyThanIndependentSamples) {
  // The point of the pixel's pattern: 16 rays as one net of 16 against four
  // independent nets of 4 (the samples' own patterns), in the penumbra above.
  const glm::dvec3 x(0.1, 0.0, -0.05);
  const double edge = (x.x + 0.15) / 2.0;
  Scene scene = scenes::squareEmitterOverFloor(s, h, Le, 1.0);
  scene.materials.push_back({"sheet", glm::dvec3(0.0), glm::dvec3(0.0)});
  scenes::addQuad(scene, {edge, h / 2, -s}, {edge, h / 2, s}, {s, h / 2, s}, {s, h / 2, -s}, 2);
  const EmbreeScene embree(scene);
  const LightSampler light(scene);
  const int pixels = 2048;
  std::vector<double> joint, apart;
  for (int p = 0; p < pixels; ++p) {
    const std::uint32_t seed = pcgHash(std::uint32_t(p));
    double j = 0.0, a = 0.0;
    for (std::uint32_t k = 0; k < 4; ++k) {
      j += light.irradiance(embree, x, up, LightPattern{seed, 4 * k}, 4).irradiance.x / 4.0;
      a += light.irradiance(embree, x, up, LightPattern{pcgHash(seed ^ k), 0}, 4).irradiance.x / 4.0;
    }
    joint.push_back(j);
    apart.push_back(a);
  }
  const auto variance = [](const std::vector<double>& values) {
    double sum = 0.0, squares = 0.0;
    for (double v : values) sum += v, squares += v * v;
    const double mean = sum / double(values.size());
    return squares / double(values.size()) - mean * mean;
  };
  EXPECT_LT(variance(joint), variance(apart) / 1.7); // measured: 2.1 times lower
}

// As Emitters.ALampBehindAWallTakesFewOfTheRays: pixels of one ray each,
// which would go to the lamp behind the wall half the time if picked by power.
TEST(LightSampler, ALampBehindAWallTakesFewOfTheRays) {
  const Scene scene = scenes::emitterBehindAWall(s, h, Le);
  const EmbreeScene embree(scene);
  const LightSampler light(scene);
  const double expected = scenes::squareEmitterIrradiance(s, h, Le);
  EXPECT_NEAR(meanOverPixels(light, embree, {0, 0, 0}, 1, 400).value, expected, 0.01 * expected);
}
