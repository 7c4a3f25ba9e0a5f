#include "field/propagation.h"

#include "field/light_field.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

using namespace vlf;

namespace {
LightField build(const Scene& scene, std::size_t directions, int resolution, double elementSize, double tolerance = 1e-6) {
  return fields::build(scene, fields::parameters(directions, resolution, elementSize, tolerance));
}

// Largest relative deviation of the inner sides' radiance from `expected`.
double furnaceError(const LightField& field, double expected) {
  double worst = 0.0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    if (field.transport->crossings[e] == 0) continue;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(field.radiance(e, Front)[c] - expected) / expected);
  }
  return worst;
}
} // namespace

TEST(Propagation, WhiteFurnaceAtHalfAlbedoIsTwo) {
  const LightField field = build(scenes::furnaceBox(0.5, 1.0), 108, 48, 0.25);
  EXPECT_TRUE(field.solution.converged);
  EXPECT_LT(furnaceError(field, 2.0), 0.005);
  // The outer sides emit nothing and receive nothing.
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) EXPECT_EQ(field.radiance(e, Back), glm::dvec3(0.0));
}

TEST(Propagation, WhiteFurnaceAtHighAlbedoConvergesInBoundedIterations) {
  for (const double rho : {0.99, 0.999}) {
    const LightField field = build(scenes::furnaceBox(rho, 1.0), 108, 48, 0.25, 1e-7);
    EXPECT_TRUE(field.solution.converged) << rho;
    EXPECT_LT(furnaceError(field, 1.0 / (1.0 - rho)), 0.01) << rho;
    EXPECT_LT(field.solution.iterations, 400) << rho;
  }
}

TEST(Propagation, IntegratingSphereGathersEveryBounceOfItsCap) {
  // Three albedos at once: light bounces about 1.4, 2 and 5 times on average;
  // the first bounce alone would give 70%, 50% and 20% of the answer.
  const glm::dvec3 rho(0.3, 0.5, 0.8);
  const Scene scene = scenes::integratingSphere(rho, 1.0, 0.8);
  const double f = scenes::emittingAreaShare(scene);
  ASSERT_GT(f, 0.05);
  ASSERT_LT(f, 0.15);
  const LightField field = build(scene, 300, 64, 0.2, 1e-8);
  EXPECT_TRUE(field.solution.converged);
  glm::dvec3 wallSum(0.0);
  std::size_t walls = 0;
  std::vector<double> errors; // relative, per element side and channel
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    const bool cap = scene.material(field.elements.parent(e)).emits();
    const glm::dvec3 reflected = field.radiance(e, Front) - (cap ? glm::dvec3(1.0) : glm::dvec3(0.0));
    for (int c = 0; c < 3; ++c) errors.push_back(std::abs(reflected[c] / (rho[c] * f / (1.0 - rho[c])) - 1.0));
    if (!cap) {
      wallSum += reflected;
      ++walls;
    }
  }
  // Measured: the walls' mean within 0.08%, half the sides within 0.2%, 90%
  // within 1%, the worst (a cap side, its neighbours sampled at grazing
  // angles by the direct light's shadow rays) 10%.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(wallSum[c] / double(walls), rho[c] * f / (1.0 - rho[c]), 0.003 * rho[c] * f / (1.0 - rho[c]))
        << "albedo " << rho[c];
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() / 2], 0.005);
  EXPECT_LT(errors[errors.size() * 9 / 10], 0.02);
  EXPECT_LT(errors.back(), 0.15);
}

TEST(Propagation, LedgerBalancesAtEveryIteration) {
  Scene scene = scenes::squareEmitterOverFloor(0.5, 0.6, 3.0, 1.5);
  scene.materials[0].reflectance = glm::dvec3(0.6, 0.3, 0.9);
  scene.materials[1].reflectance = glm::dvec3(0.5);
  const LightField field = build(scene, 300, 64, 0.2, 1e-8);
  ASSERT_GT(field.solution.ledger.size(), 3u);
  for (const LedgerEntry& e : field.solution.ledger) EXPECT_LT(e.imbalance(), 1e-6) << "iteration " << e.iteration;
  const LedgerEntry& last = field.solution.ledger.back();
  // Converged: everything emitted is absorbed or escapes, up to the direct
  // light's quadrature term.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(last.absorbed[c] + last.escaped[c] + last.quadrature[c], last.emitted[c], 1e-7 * last.emitted[c]);
  // The emitted power is the emitter's pi * area * Le, up to the projected-area discretisation.
  EXPECT_NEAR(last.emitted.x, std::numbers::pi * 1.0 * 3.0, 0.02 * std::numbers::pi * 3.0);
}

TEST(Propagation, IrradianceBelowASquareEmitterMatchesTheFormFactor) {
  const double s = 0.5, h = 0.5, L = 1.0;
  const Scene scene = scenes::squareEmitterOverFloor(s, h, L, 1.0);
  const FieldParameters preset = FieldParameters::preset(Quality::Default, scene);
  const LightField field = fields::build(scene, preset);
  // The floor element nearest the centre; the analytic value at its centroid.
  double best = 1e30;
  std::uint32_t centre = 0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    if (field.elements.parent(e) >= 2) continue;
    const double d = glm::length(field.elements.centroid(scene, e));
    if (d < best) { best = d; centre = e; }
  }
  const glm::dvec3 p = field.elements.centroid(scene, centre);
  // Corner form factors of the four rectangles around the point below p.
  auto corner = [&](double a, double b) {
    const double X = a / h, Y = b / h, A = std::sqrt(1 + X * X), B = std::sqrt(1 + Y * Y);
    return (X / A * std::atan(Y / A) + Y / B * std::atan(X / B)) / (2 * std::numbers::pi);
  };
  const double F = corner(s - p.x, s - p.z) + corner(s + p.x, s - p.z) + corner(s - p.x, s + p.z) + corner(s + p.x, s + p.z);
  const double expected = std::numbers::pi * L * F;
  EXPECT_NEAR(expected, scenes::squareEmitterIrradiance(s, h, L), 0.02 * expected); // p is near the centre
  const double got = field.solution.irradiance[sideIndex(centre, Front)].x;
  EXPECT_NEAR(got, expected, 0.01 * expected);
}
