#include "render/renderer.h"

#include "util/error.h"
#include "geometry/obj_loader.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <numbers>

using namespace vlf;

namespace {

// A scene with its field, shading and accelerator (which refer to one
// another, so it stays where it is built). Elements of `elementFraction` of
// the scene's radius.
struct Rendered {
  Scene scene;
  LightField field;
  std::unique_ptr<FieldShading> shading;
  std::unique_ptr<EmbreeScene> embree;

  Rendered(Scene s, std::size_t directions, int resolution, double elementFraction) : scene(std::move(s)) {
    FieldParameters p;
    p.directions = directions;
    p.resolution = resolution;
    p.elementSize = elementFraction * scene.bounds().radius();
    p.tolerance = 1e-5;
    field = fields::build(scene, p);
    shading = std::make_unique<FieldShading>(scene, field);
    embree = std::make_unique<EmbreeScene>(scene);
  }
  Rendered(const Rendered&) = delete;
  Rendered& operator=(const Rendered&) = delete;

  Image image(const Camera& camera, RenderOptions options) const {
    options.quiet = true;
    return render(scene, *embree, *shading, camera, options);
  }
};

// A camera at `eye` looking at the origin, y up.
Camera lookingAtOrigin(const glm::dvec3& eye, int width, int height, double fovDegrees) {
  Camera camera;
  camera.eye = eye;
  camera.at = {0.0, 0.0, 0.0};
  camera.width = width;
  camera.height = height;
  camera.fovDegrees = fovDegrees;
  return camera;
}

RenderOptions withMode(FieldMode mode, int spp, int lightSamples = 4) {
  RenderOptions o;
  o.mode = mode;
  o.samplesPerPixel = spp;
  o.lightSamples = lightSamples;
  return o;
}

const Rendered& cornell() {
  static const Rendered r(loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true), 108, 32, 1.0 / 8.0);
  return r;
}

double mean(const Image& image) {
  double sum = 0.0;
  for (const glm::vec3& p : image.pixels) sum += (p.x + p.y + p.z) / 3.0;
  return sum / double(image.pixels.size());
}

// Mean of |a - b| over pixels and channels, relative to the mean of b.
double meanDifference(const Image& a, const Image& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) sum += std::abs(a.pixels[i][c] - b.pixels[i][c]) / 3.0;
  return sum / double(a.pixels.size()) / mean(b);
}

// Intensity-weighted centroid of the image, in image coordinates.
glm::dvec2 centroid(const Image& image) {
  glm::dvec2 sum(0.0);
  double total = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double w = image.at(x, y).x;
      sum += w * glm::dvec2(x + 0.5, y + 0.5);
      total += w;
    }
  return sum / total;
}

} // namespace

TEST(Renderer, FurnaceRendersTwoEverywhereInEveryMode) {
  const Rendered furnace(scenes::furnaceBox(0.5, 1.0), 108, 32, 0.25);
  auto expectTwo = [&](const Camera& camera, const RenderOptions& options) {
    const Image image = furnace.image(camera, options);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(image.at(x, y)[c], 2.0, 0.01) << "mode " << int(options.mode) << " pixel " << x << "," << y;
  };
  Camera camera;
  camera.width = camera.height = 16;
  // A wide view, edges and corners included.
  camera.eye = {0.5, 0.5, 0.6};
  camera.at = {0.3, 0.4, 0.0};
  camera.fovDegrees = 90;
  expectTwo(camera, withMode(FieldMode::Elements, 1));
  expectTwo(camera, withMode(FieldMode::Lookup, 3));
  // Hybrid samples the twelve emitting triangles by area; next to an edge the
  // adjacent face's 1/r^2 makes that noisy, so here a view of the middle of a
  // face (at least 0.2 from its edges) and many shadow rays.
  camera.eye = {0.5, 0.5, 0.5};
  camera.at = {0.5, 0.5, 0.0};
  camera.fovDegrees = 60;
  expectTwo(camera, withMode(FieldMode::Hybrid, 4, 4096));
}

TEST(Renderer, RowZeroIsTheTopOfTheView) {
  // An emitter wall across the upper part of the view only; nothing below.
  Scene scene;
  scene.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(1.0)});
  scenes::addQuad(scene, {-3, 0.4, -2}, {3, 0.4, -2}, {3, 3, -2}, {-3, 3, -2}, 0); // faces +z
  const Rendered wall(std::move(scene), 108, 32, 0.2);
  Camera camera;
  camera.eye = {0, 0, 0};
  camera.at = {0, 0, -1};
  camera.fovDegrees = 60;
  camera.width = 24;
  camera.height = 20;
  const Image image = wall.image(camera, withMode(FieldMode::Hybrid, 1));
  for (int x = 0; x < image.width; ++x) {
    EXPECT_FLOAT_EQ(image.at(x, 0).x, 1.0f) << x;
    EXPECT_FLOAT_EQ(image.at(x, image.height - 1).x, 0.0f) << x; // the black background
  }
  // The edge, at height 0.4 where the half height of the view is 2 tan 30 =
  // 1.155, lies 34.6% of the half image above the centre.
  const int edgeRow = int((1.0 - 0.4 / (2.0 * std::tan(std::numbers::pi / 6))) * image.height / 2.0);
  EXPECT_GT(image.at(0, edgeRow - 1).x, 0.5f);
  EXPECT_LT(image.at(0, edgeRow + 1).x, 0.5f);
}

TEST(Renderer, ASmallEmitterLandsWhereTheCameraProjectsIt) {
  // A small square emitter facing +z, seen from cameras in front of it.
  const glm::dvec3 centre(0.3, -0.2, 0.0);
  const double half = 0.06;
  const glm::dvec3 corners[4] = {centre + glm::dvec3(-half, -half, 0), centre + glm::dvec3(half, -half, 0),
                                 centre + glm::dvec3(half, half, 0), centre + glm::dvec3(-half, half, 0)};
  Scene scene;
  scene.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(1.0)});
  scenes::addQuad(scene, corners[0], corners[1], corners[2], corners[3], 0);
  const Rendered light(std::move(scene), 108, 32, 0.5);
  Camera camera;
  camera.width = 96;
  camera.height = 64;
  camera.fovDegrees = 30;
  std::optional<glm::dvec2> previous;
  for (const auto& [eye, at] : {std::pair{glm::dvec3(0, 0, 3), glm::dvec3(0, 0, 0)},
                                std::pair{glm::dvec3(0.6, 0.3, 2.5), glm::dvec3(0.1, 0, 0)},
                                std::pair{glm::dvec3(-0.4, -0.5, 2.0), glm::dvec3(0.3, 0, -0.2)}}) {
    camera.eye = eye;
    camera.at = at;
    // Where the camera says the square goes: the area centroid of its projected corners.
    glm::dvec2 q[4];
    for (int k = 0; k < 4; ++k) {
      const auto p = camera.project(corners[k]);
      ASSERT_TRUE(p.has_value());
      q[k] = *p;
    }
    glm::dvec2 moment(0.0);
    double area = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double cross = q[k].x * q[(k + 1) % 4].y - q[(k + 1) % 4].x * q[k].y;
      area += cross / 2.0;
      moment += cross * (q[k] + q[(k + 1) % 4]) / 6.0;
    }
    const glm::dvec2 expected = moment / area;
    const Image image = light.image(camera, withMode(FieldMode::Elements, 64));
    const glm::dvec2 found = centroid(image);
    EXPECT_NEAR(found.x, expected.x, 0.05) << eye.x;
    EXPECT_NEAR(found.y, expected.y, 0.05) << eye.x;
    // Each pixel's value is the fraction of it the square covers.
    double covered = 0.0;
    for (const glm::vec3& p : image.pixels) covered += p.x;
    EXPECT_NEAR(covered, std::abs(area), 0.01 * std::abs(area)) << eye.x;
    if (previous) {
      EXPECT_GT(glm::length(found - *previous), 2.0) << "the image must move with the camera";
    }
    previous = found;
  }
}

TEST(Renderer, EdgePixelsTakeMoreSamplesAndOnlyThey) {
  // A small emitter against the black background: each pixel's exact value
  // is the fraction of it the square covers. One sample per pixel aliases the
  // outline; edge samples must take the error down there and leave every
  // other pixel as it was.
  Scene scene;
  scene.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(1.0)});
  scenes::addQuad(scene, {-0.2, -0.15, 0}, {0.25, -0.2, 0}, {0.2, 0.25, 0}, {-0.25, 0.2, 0}, 0);
  const Rendered light(std::move(scene), 108, 32, 0.5);
  const Camera camera = lookingAtOrigin({0.05, 0.02, 2.0}, 64, 48, 20);
  RenderOptions truthOptions = withMode(FieldMode::Elements, 1024);
  truthOptions.edgeSamplesPerPixel = 1;
  RenderOptions aliased = withMode(FieldMode::Elements, 1), adaptive = aliased;
  aliased.edgeSamplesPerPixel = 1;
  adaptive.edgeSamplesPerPixel = 64;
  const Image truth = light.image(camera, truthOptions), one = light.image(camera, aliased),
              edges = light.image(camera, adaptive);
  double errorOne = 0.0, errorEdges = 0.0;
  std::size_t changed = 0;
  for (std::size_t i = 0; i < truth.pixels.size(); ++i) {
    errorOne += std::abs(one.pixels[i].x - truth.pixels[i].x);
    errorEdges += std::abs(edges.pixels[i].x - truth.pixels[i].x);
    if (one.pixels[i] != edges.pixels[i]) ++changed;
  }
  EXPECT_GT(errorOne, 10.0); // the outline is some 100 pixels long
  EXPECT_LT(errorEdges, errorOne / 4.0);
  EXPECT_GT(changed, 0u);
  EXPECT_LT(changed, truth.pixels.size() / 5) << "only pixels at the outline change";
}

// Counts the shading calls on each material (0 and 1).
class CountingShader : public SurfaceShader {
public:
  CountingShader(const SurfaceShader& shader, const Scene& scene) : shader_(shader), scene_(scene) {}
  glm::dvec3 radiance(const EmbreeScene& occluders, const SurfacePoint& point, const glm::dvec3& toEye,
                      const ShadingSettings& settings, SampleRandom& random) const override {
    ++calls[scene_.triangleMaterial[point.triangle]];
    return shader_.radiance(occluders, point, toEye, settings, random);
  }
  mutable std::array<std::atomic<long>, 2> calls{};

private:
  const SurfaceShader& shader_;
  const Scene& scene_;
};

TEST(Renderer, AnEmittersRimTakesMoreSamplesThanOtherEdges) {
  // A light and a grey card of one size, mirror images in the view, against
  // the black background: their outlines cross the same pixels alike. A rim
  // pixel takes 1 sample without edge samples, N on a card's outline and 8 N
  // on the light's; a fraction c of them lands on the square, so the
  // outlines' extra samples are in the ratio (8 N - 1) c / (N - 1) c.
  Scene scene;
  scene.materials = {{"light", glm::dvec3(0.0), glm::dvec3(1.0)}, {"card", glm::dvec3(0.5), glm::dvec3(0.0)}};
  scenes::addQuad(scene, {-0.3, -0.1, 0}, {-0.1, -0.1, 0}, {-0.1, 0.1, 0}, {-0.3, 0.1, 0}, 0);
  scenes::addQuad(scene, {0.1, -0.1, 0}, {0.3, -0.1, 0}, {0.3, 0.1, 0}, {0.1, 0.1, 0}, 1);
  const Rendered squares(std::move(scene), 108, 32, 0.5);
  const Camera camera = lookingAtOrigin({0.0, 0.0, 2.0}, 64, 32, 20);
  const auto calls = [&](int edgeSamples) {
    const CountingShader counter(*squares.shading, squares.scene);
    RenderOptions options = withMode(FieldMode::Elements, 1);
    options.edgeSamplesPerPixel = edgeSamples;
    options.quiet = true;
    render(squares.scene, *squares.embree, counter, camera, options);
    return std::array<long, 2>{counter.calls[0].load(), counter.calls[1].load()};
  };
  const int n = 4;
  const auto single = calls(1), edges = calls(n);
  const double light = double(edges[0] - single[0]), card = double(edges[1] - single[1]);
  ASSERT_GT(card, 50.0); // the card's outline is some 80 pixels long
  EXPECT_NEAR(light / card, (8.0 * n - 1.0) / (n - 1.0), 1.0);
}

TEST(Renderer, ImagesDoNotDependOnTheThreadCount) {
  const Camera camera = cornellBoxCamera(40, 40);
  Image one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = cornell().image(camera, withMode(FieldMode::Hybrid, 3));
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = cornell().image(camera, withMode(FieldMode::Hybrid, 3));
  }
  ASSERT_EQ(one.pixels.size(), two.pixels.size());
  for (std::size_t i = 0; i < one.pixels.size(); ++i) ASSERT_EQ(one.pixels[i], two.pixels[i]) << i;
}

TEST(Renderer, HybridDirectLightConverges) {
  const Camera camera = cornellBoxCamera(64, 64);
  const Image coarse = cornell().image(camera, withMode(FieldMode::Hybrid, 4, 16));
  const Image fine = cornell().image(camera, withMode(FieldMode::Hybrid, 4, 64));
  EXPECT_LT(meanDifference(coarse, fine), 0.02);
}

TEST(Renderer, ModesAgreeOnTheCornellBoxOnAverage) {
  // Below the light: the lookup blurs the light into the ceiling around it,
  // which would dominate the means. The modes read the same solution in
  // different ways: measured, the elements' mean is 1.2% and the lookup's
  // 2.5% below the hybrid's here (the images are deterministic); the bounds
  // are about 1.6 times those, a mode 5% off fails.
  const Camera camera = cornellBoxCamera(48, 48);
  auto lowerMean = [&](FieldMode mode) {
    const Image image = cornell().image(camera, withMode(mode, 4, 16));
    double sum = 0.0;
    for (int y = image.height / 4; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) sum += image.at(x, y).x + image.at(x, y).y + image.at(x, y).z;
    return sum;
  };
  const double hybrid = lowerMean(FieldMode::Hybrid);
  EXPECT_NEAR(lowerMean(FieldMode::Elements), hybrid, 0.02 * hybrid);
  EXPECT_NEAR(lowerMean(FieldMode::Lookup), hybrid, 0.04 * hybrid);
}

// A shader that hides what its shadow rays saw: the renderer then gives
// every pixel the same shadow rays.
class WithoutVisibility : public SurfaceShader {
public:
  explicit WithoutVisibility(const SurfaceShader& shader) : shader_(shader) {}
  glm::dvec3 radiance(const EmbreeScene& occluders, const SurfacePoint& point, const glm::dvec3& toEye,
                      const ShadingSettings& settings, SampleRandom& random) const override {
    return shader_.radiance(occluders, point, toEye, settings, random);
  }

private:
  const SurfaceShader& shader_;
};

TEST(Renderer, PenumbraPixelsTakeMoreShadowRays) {
  // A grey floor under a square emitter, half of it behind a black sheet low
  // over the floor (the penumbra 0.125 wide, at x in [-0.0625, 0.0625]):
  // nothing else reflects, so all the noise is the penumbra's. The
  // pixels whose shadow rays disagree take more, and the penumbra's error
  // against a converged image falls; the pixels away from it are exact either way.
  Scene scene = scenes::squareEmitterOverFloor(0.25, 0.5, 2.0, 1.0);
  scene.materials[0].reflectance = glm::dvec3(0.5);
  scene.materials.push_back({"sheet", glm::dvec3(0.0), glm::dvec3(0.0)});
  scenes::addQuad(scene, {0.0, 0.1, -1.0}, {0.0, 0.1, 1.0}, {1.0, 0.1, 1.0}, {1.0, 0.1, -1.0}, 2);
  const Rendered floor(std::move(scene), 108, 32, 0.25);
  const WithoutVisibility uniform(*floor.shading);
  Camera camera;
  camera.eye = {-0.1, 0.45, 0.0};
  camera.at = {-0.1, 0.0, 0.0};
  camera.up = {0.0, 0.0, 1.0};
  camera.fovDegrees = 60;
  camera.width = camera.height = 96;
  auto image = [&](const SurfaceShader& shader, int lightSamples) {
    RenderOptions options = withMode(FieldMode::Hybrid, 4, lightSamples);
    options.quiet = true;
    return render(floor.scene, *floor.embree, shader, camera, options);
  };
  const Image truth = image(uniform, 512), even = image(uniform, 4), adaptive = image(*floor.shading, 4);
  double errorEven = 0.0, errorAdaptive = 0.0;
  std::size_t penumbra = 0;
  for (std::size_t i = 0; i < truth.pixels.size(); ++i) {
    const double t = truth.pixels[i].x, e = even.pixels[i].x - t, a = adaptive.pixels[i].x - t;
    errorEven += e * e;
    errorAdaptive += a * a;
    if (even.pixels[i] != adaptive.pixels[i]) ++penumbra;
  }
  EXPECT_GT(penumbra, truth.pixels.size() / 20);
  EXPECT_LT(penumbra, truth.pixels.size() / 2) << "only the pixels near the shadow's edge change";
  EXPECT_LT(errorAdaptive, errorEven / 1.8); // measured: 2.4 times lower
}

TEST(Renderer, ReportsProgressToTheEnd) {
  double last = 0.0;
  RenderOptions options = withMode(FieldMode::Elements, 1);
  options.observer = [&](double fraction) { last = fraction; };
  cornell().image(cornellBoxCamera(20, 20), options);
  EXPECT_EQ(last, 1.0);
}

TEST(Renderer, RefusesBadSampleCountsAndCameras) {
  Camera camera = cornellBoxCamera(8, 8);
  EXPECT_THROW(cornell().image(camera, withMode(FieldMode::Hybrid, 0)), InputError);
  EXPECT_THROW(cornell().image(camera, withMode(FieldMode::Hybrid, 1, 0)), InputError);
  camera.at = camera.eye;
  EXPECT_THROW(cornell().image(camera, withMode(FieldMode::Hybrid, 1)), InputError);
}
