#include "field/emitters.h"

#include "geometry/embree_scene.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

using namespace vlf;

namespace {

// Form factor from a point to an a x b rectangle seen from above one of its
// corners at distance h, parallel to it.
double cornerFormFactor(double a, double b, double h) {
  const double X = a / h, Y = b / h, A = std::sqrt(1 + X * X), B = std::sqrt(1 + Y * Y);
  return (X / A * std::atan(Y / A) + Y / B * std::atan(X / B)) / (2 * std::numbers::pi);
}

double irradianceAt(const Scene& scene, const glm::dvec3& x, const glm::dvec3& n, int samples, std::uint64_t seed = 1) {
  const EmbreeScene embree(scene);
  const Emitters emitters(scene);
  return emitters.irradiance(embree, x, n, samples, seed).x;
}

Scene scaled(Scene scene, double factor) {
  for (glm::dvec3& p : scene.positions) p *= factor;
  return scene;
}

const double s = 0.5, h = 0.5, L = 3.0;
const glm::dvec3 up(0, 1, 0);

} // namespace

TEST(Emitters, BelowTheCentreOfASquareEmitterMatchesTheFormFactor) {
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  const double expected = scenes::squareEmitterIrradiance(s, h, L);
  EXPECT_NEAR(irradianceAt(scene, {0, 0, 0}, up, 256 * 256), expected, 0.005 * expected);
}

TEST(Emitters, OffCentreMatchesTheSumOfCornerFormFactors) {
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  const double x = 0.3, z = -0.1;
  const double F = cornerFormFactor(s - x, s - z, h) + cornerFormFactor(s + x, s - z, h) +
                   cornerFormFactor(s - x, s + z, h) + cornerFormFactor(s + x, s + z, h);
  EXPECT_NEAR(irradianceAt(scene, {x, 0, z}, up, 256 * 256), std::numbers::pi * L * F, 0.005 * std::numbers::pi * L * F);
}

TEST(Emitters, UnoccludedIsExactWithAnyCount) {
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  const double expected = scenes::squareEmitterIrradiance(s, h, L);
  for (int samples : {1, 3, 5, 64}) EXPECT_NEAR(irradianceAt(scene, {0, 0, 0}, up, samples), expected, 1e-9 * expected);
}

// Every wall of a closed box emits: plain area sampling has unbounded variance
// next to the edges, the analytic term is exact there.
TEST(Emitters, ExactNextToAnAdjacentEmitter) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  for (const glm::dvec3& x : {glm::dvec3(0.5, 0.0, 0.5), glm::dvec3(1e-4, 0.0, 0.5), glm::dvec3(1e-3, 0.0, 1e-3)})
    EXPECT_NEAR(irradianceAt(box, x, up, 4), std::numbers::pi, 1e-9) << x.x << " " << x.z;
}

// In a penumbra the ratio estimator is consistent: with many samples it agrees
// with the unbiased plain estimate, computed here by brute force.
TEST(Emitters, PenumbraConvergesToTheVisibleIntegral) {
  Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  scenes::addQuad(scene, {-0.8, h / 2, -0.8}, {0.0, h / 2, -0.8}, {0.0, h / 2, 0.8}, {-0.8, h / 2, 0.8}, 0);
  const EmbreeScene embree(scene);
  const glm::dvec3 x(0.05, 0.0, 0.0);
  // Brute force: a fine grid over the emitter, each cell with a shadow ray.
  const int n = 400;
  double reference = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const glm::dvec3 y(-s + (i + 0.5) * 2 * s / n, h, -s + (j + 0.5) * 2 * s / n);
      const glm::dvec3 d = y - x;
      const double r2 = glm::dot(d, d), r = std::sqrt(r2);
      if (embree.occluded(x, d / r, 1e-6, r - 1e-6)) continue;
      reference += L * (d.y / r) * (d.y / r) / r2 * (2 * s / n) * (2 * s / n);
    }
  ASSERT_GT(reference, 0.1);
  EXPECT_NEAR(irradianceAt(scene, x, up, 4096), reference, 0.01 * reference);
}

TEST(Emitters, AnOccluderBetweenGivesZero) {
  Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  // A black square wider than the emitter halfway up, facing either way.
  scenes::addQuad(scene, {-0.8, h / 2, -0.8}, {0.8, h / 2, -0.8}, {0.8, h / 2, 0.8}, {-0.8, h / 2, 0.8}, 0);
  EXPECT_EQ(irradianceAt(scene, {0, 0, 0}, up, 1024), 0.0);
  EXPECT_EQ(irradianceAt(scene, {0.1, 0, -0.2}, up, 1024), 0.0);
}

TEST(Emitters, AnEmitterSeenFromItsBackGivesZero) {
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  // Above the emitter, facing down at its back.
  EXPECT_EQ(irradianceAt(scene, {0, 2 * h, 0}, -up, 1024), 0.0);
  // Below it but facing away (the back of the floor).
  EXPECT_EQ(irradianceAt(scene, {0, 0, 0}, -up, 1024), 0.0);
}

TEST(Emitters, DoesNotDependOnTheSceneScale) {
  Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  // A black occluder over part of the emitter, so that the shadow rays matter.
  scenes::addQuad(scene, {-0.8, h / 2, -0.8}, {0.0, h / 2, -0.8}, {0.0, h / 2, 0.1}, {-0.8, h / 2, 0.1}, 0);
  const glm::dvec3 x(0.05, 0.0, 0.02);
  const double reference = irradianceAt(scene, x, up, 64 * 64);
  EXPECT_GT(reference, 0.0);
  EXPECT_LT(reference, 0.8 * scenes::squareEmitterIrradiance(s, h, L));
  for (double factor : {1e-3, 1e4})
    EXPECT_NEAR(irradianceAt(scaled(scene, factor), factor * x, up, 64 * 64), reference, 1e-6 * reference) << factor;
}

TEST(Emitters, IsDeterministicGivenTheSeed) {
  Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  scenes::addQuad(scene, {-0.8, h / 2, -0.8}, {0.0, h / 2, -0.8}, {0.0, h / 2, 0.1}, {-0.8, h / 2, 0.1}, 0);
  EXPECT_EQ(irradianceAt(scene, {0.1, 0, 0.1}, up, 16, 5), irradianceAt(scene, {0.1, 0, 0.1}, up, 16, 5));
  EXPECT_NE(irradianceAt(scene, {0.1, 0, 0.1}, up, 16, 5), irradianceAt(scene, {0.1, 0, 0.1}, up, 16, 6));
}

TEST(Emitters, NoEmittersGiveZero) {
  Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  scene.materials[1].emission = glm::dvec3(0.0);
  const Emitters emitters(scene);
  EXPECT_TRUE(emitters.empty());
  EXPECT_EQ(irradianceAt(scene, {0, 0, 0}, up, 16), 0.0);
}

TEST(Emitters, SmallEmittersTendToAPointSourceWithoutRoundingLoss) {
  // A square of half side s at height 1, seen from off-axis: E / (Le A cos^2 / r^2)
  // tends to 1 as (s / r)^2, on both sides of the switch to the point form
  // (size / distance 1e-4), and does not drift off for tiny s.
  const glm::dvec3 x(0.3, 0.0, 0.2), n(0.0, 1.0, 0.0);
  for (double s : {1e-2, 1e-3, 4.0e-5, 3.0e-5, 1e-6, 1e-9}) {
    const Emitters emitters(scenes::squareEmitterOverFloor(s, 1.0, 1.0, 2.0));
    const glm::dvec3 d = glm::dvec3(0.0, 1.0, 0.0) - x;
    const double r2 = glm::dot(d, d), cosine = d.y / std::sqrt(r2);
    const double point = 4.0 * s * s * cosine * cosine / r2;
    const double ratio = emitters.unoccludedIrradiance(x, n).x / point;
    EXPECT_NEAR(ratio, 1.0, 4.0 * s * s / r2 + 1e-9) << "half side " << s;
  }
}

// Rays picked by power would go to the lamp behind the wall half the time,
// and a set that lands only there sees nothing: one estimate in two would be
// 0. Picked by what each lamp gives the point unoccluded, a ray goes there
// about once in a thousand.
TEST(Emitters, ALampBehindAWallTakesFewOfTheRays) {
  const Scene scene = scenes::emitterBehindAWall(s, h, L);
  const double expected = scenes::squareEmitterIrradiance(s, h, L);
  double sum = 0.0;
  const int seeds = 400;
  for (int seed = 0; seed < seeds; ++seed) sum += irradianceAt(scene, {0, 0, 0}, up, 1, std::uint64_t(seed));
  EXPECT_NEAR(sum / seeds, expected, 0.01 * expected);
}

// With one lamp the rays are shared among its triangles by power, as
// samplePoint(a, b) shares them: the same points.
TEST(Emitters, OneLampIsSampledAsByPower) {
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  const Emitters emitters(scene);
  const Emitters::Seen seen = emitters.seenFrom({0.1, 0, 0.2}, up);
  for (double a : {0.0, 0.1, 0.49, 0.5, 0.77, 0.999}) {
    const Emitters::PointSample byPower = emitters.samplePoint(a, 0.3), bySight = emitters.samplePoint(seen, a, 0.3);
    EXPECT_EQ(bySight.position, byPower.position) << a;
    EXPECT_EQ(bySight.areaPdf, byPower.areaPdf) << a;
  }
}

namespace {

// A lamp at height h facing down: the cells (i, j) of a grid of unit cells
// whose `cell` is true, two triangles each with shared vertices. With
// `split`, every other triangle takes a second material of the same
// emission, so that no two triangles join into one lamp: the sum over
// triangles that the outline must reproduce.
Scene gridLamp(int cellsX, int cellsZ, const std::function<bool(int, int)>& cell, double h, double L, bool split) {
  Scene scene;
  scene.materials.push_back({"light", glm::dvec3(0.0), glm::dvec3(L)});
  scene.materials.push_back({"twin", glm::dvec3(0.0), glm::dvec3(L)});
  const auto vertex = [&](int i, int j) { return std::uint32_t(j * (cellsX + 1) + i); };
  for (int j = 0; j <= cellsZ; ++j)
    for (int i = 0; i <= cellsX; ++i) scene.positions.push_back({0.25 * i - 0.4, h, 0.25 * j - 0.3});
  for (int j = 0; j < cellsZ; ++j)
    for (int i = 0; i < cellsX; ++i) {
      if (!cell(i, j)) continue;
      // Counter-clockwise seen from below: the front faces -y.
      scene.triangles.emplace_back(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      scene.triangles.emplace_back(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
      scene.triangleMaterial.push_back(0);
      scene.triangleMaterial.push_back(split ? 1 : 0);
    }
  return scene;
}

// Receivers below, beside and tilted towards or away from the lamp, so that
// its outline is clipped by their horizons too.
void expectOutlineMatchesTriangles(const Scene& lamp, const Scene& triangles) {
  const Emitters whole(lamp), apart(triangles);
  for (const glm::dvec3& x : {glm::dvec3(0.0, 0.0, 0.0), glm::dvec3(0.7, 0.2, -0.4), glm::dvec3(0.1, 0.45, 0.2)})
    for (const glm::dvec3& n : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, 0.3, 0)),
                                glm::normalize(glm::dvec3(-0.2, 0.1, 1)), glm::normalize(glm::dvec3(0.3, -1, 0.2))}) {
      const double expected = apart.unoccludedIrradiance(x, n).x;
      EXPECT_NEAR(whole.unoccludedIrradiance(x, n).x, expected, 1e-12 * std::max(expected, 1.0))
          << "at " << x.x << "," << x.y << "," << x.z << " facing " << n.x << "," << n.y << "," << n.z;
    }
}

} // namespace

// A rectangular lamp cut into 4 x 3 cells (24 triangles, straight sides
// with corners along them) is one polygon of 4 corners to Lambert's formula.
TEST(Emitters, ALampCutIntoCellsIsItsOutline) {
  const auto all = [](int, int) { return true; };
  const double height = 0.5, L = 2.0;
  expectOutlineMatchesTriangles(gridLamp(4, 3, all, height, L, false), gridLamp(4, 3, all, height, L, true));
  // Below its corner (-0.4, -0.3), parallel: the form factor of a 1 x 0.75 rectangle.
  const Emitters lamp(gridLamp(4, 3, all, height, L, false));
  const double expected = std::numbers::pi * L * cornerFormFactor(1.0, 0.75, height);
  EXPECT_NEAR(lamp.unoccludedIrradiance({-0.4, 0.0, -0.3}, up).x, expected, 1e-12 * expected);
}

// A notched lamp (an L) and one with a hole are not one convex polygon: the
// hole's edges are a second loop, which the outer loop alone would miss.
TEST(Emitters, NotchedAndHoledLampsGiveWhatTheirTrianglesGive) {
  const auto notched = [](int i, int j) { return i < 1 || j < 1; };
  const auto holed = [](int i, int j) { return i != 1 || j != 1; };
  expectOutlineMatchesTriangles(gridLamp(3, 3, notched, 0.5, 2.0, false), gridLamp(3, 3, notched, 0.5, 2.0, true));
  expectOutlineMatchesTriangles(gridLamp(3, 3, holed, 0.5, 2.0, false), gridLamp(3, 3, holed, 0.5, 2.0, true));
}
