#include "field/light_field.h"

#include "util/error.h"
#include "geometry/obj_loader.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <numbers>

using namespace vlf;
using namespace vlf::fields;

namespace {
FieldParameters params(std::size_t directions, int resolution, double elementSize) {
  FieldParameters p = parameters(directions, resolution, elementSize, 1e-6);
  p.directSamples = 0; // the field carries the emitters' light too: its own accuracy is measured
  return p;
}

// Mean relative error of the direct irradiance on the floor's front against
// the analytic form factor, over floor elements under the emitter.
double formFactorError(const FieldParameters& p) {
  const double s = 0.5, h = 0.5;
  const Scene scene = scenes::squareEmitterOverFloor(s, h, 1.0, 1.0);
  const LightField field = buildLightField(scene, p, quiet());
  auto corner = [&](double a, double b) {
    const double X = a / h, Y = b / h, A = std::sqrt(1 + X * X), B = std::sqrt(1 + Y * Y);
    return (X / A * std::atan(Y / A) + Y / B * std::atan(X / B)) / (2 * std::numbers::pi);
  };
  double sum = 0.0;
  int count = 0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    if (field.elements.parent(e) >= 2) continue;
    const glm::dvec3 c = field.elements.centroid(scene, e);
    if (std::abs(c.x) > 0.4 || std::abs(c.z) > 0.4) continue;
    const double F = corner(s - c.x, s - c.z) + corner(s + c.x, s - c.z) + corner(s - c.x, s + c.z) + corner(s + c.x, s + c.z);
    sum += std::abs(field.solution.irradiance[sideIndex(e, Front)].x - std::numbers::pi * F) / (std::numbers::pi * F);
    ++count;
  }
  return sum / count;
}

Scene cornellBox() { return loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true); }
} // namespace

TEST(LightField, ResultsDoNotDependOnTheThreadCount) {
  const Scene scene = cornellBox();
  const FieldParameters p = FieldParameters::preset(Quality::Draft, scene);
  LightField one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = buildLightField(scene, p, quiet());
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = buildLightField(scene, p, quiet());
  }
  ASSERT_EQ(one.solution.radiance.size(), two.solution.radiance.size());
  for (std::size_t x = 0; x < one.solution.radiance.size(); ++x) ASSERT_EQ(one.solution.radiance[x], two.solution.radiance[x]) << x;
  EXPECT_EQ(one.solution.iterations, two.solution.iterations);
}

TEST(LightField, ErrorFallsAsDirectionsAndRaysGrow) {
  const double coarse = formFactorError(params(108, 32, 0.1));
  const double moreDirections = formFactorError(params(768, 32, 0.1));
  const double moreBoth = formFactorError(params(768, 128, 0.1));
  EXPECT_LT(moreDirections, coarse);
  EXPECT_LT(moreBoth, moreDirections);
  EXPECT_LT(moreBoth, 0.03);
}

TEST(LightField, RadianceDoesNotDependOnScaleOrTranslation) {
  const Scene base = cornellBox();
  const FieldParameters p = FieldParameters::preset(Quality::Draft, base);
  const LightField reference = buildLightField(base, p, quiet());
  struct Case {
    double scale;
    glm::dvec3 offset;
  };
  for (const Case& c : {Case{1e-3, glm::dvec3(0.0)}, Case{1e4, glm::dvec3(0.0)}, Case{1.0, glm::dvec3(1e5, -1e5, 1e5)}}) {
    glm::dmat4 m(c.scale);
    m[3] = glm::dvec4(c.offset, 1.0);
    Scene moved;
    moved.append(base, m);
    FieldParameters q = p;
    q.elementSize *= c.scale;
    const LightField field = buildLightField(moved, q, quiet());
    ASSERT_EQ(field.elements.size(), reference.elements.size());
    double worst = 0.0;
    for (std::uint32_t e = 0; e < field.elements.size(); ++e)
      for (int ch = 0; ch < 3; ++ch) {
        const double a = reference.radiance(e, Front)[ch], b = field.radiance(e, Front)[ch];
        if (a > 1e-3) worst = std::max(worst, std::abs(a - b) / a);
      }
    EXPECT_LT(worst, 0.005) << "scale " << c.scale << " offset " << c.offset.x;
  }
}

TEST(LightField, TheMemoryGuardRefusesAbsurdResolutionsAtOnce) {
  const Scene scene = cornellBox();
  FieldParameters p = FieldParameters::preset(Quality::Default, scene);
  p.resolution = 8000;
  try {
    buildLightField(scene, p, quiet());
    FAIL() << "expected the memory guard to refuse";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("resolution 8000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("would fit"), std::string::npos) << e.what();
  }
}

TEST(LightField, AClosedBoxLeaksNothingAndIsTwoEverywhereAtEveryPreset) {
  // Six inward faces, each emitting and reflecting: nothing escapes but the
  // few rays that slip through the box's edges (8 of 6.3 M crossings at the
  // default preset); what the direct-light points and the crossing counts
  // make of the emitted power is the quadrature term, not a leak. Every
  // inner side sees the box whole, so its radiance is Le / (1 - rho) = 2.
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  for (const Quality quality : {Quality::Draft, Quality::Default, Quality::High}) {
    SCOPED_TRACE(toString(quality));
    const LightField field = buildLightField(box, FieldParameters::preset(quality, box), quiet());
    const LedgerEntry& last = field.solution.ledger.back();
    EXPECT_LT(last.imbalance(), 1e-9);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(last.escaped[c], 0.0, 1e-5 * last.emitted[c]);
      EXPECT_GT(std::abs(last.quadrature[c]), 1e-7 * last.emitted[c]) << "the counts are not the areas";
      EXPECT_LT(std::abs(last.quadrature[c]), 0.01 * last.emitted[c]);
    }
    double lowest = INFINITY, highest = 0.0;
    for (std::uint32_t e = 0; e < field.elements.size(); ++e)
      for (int c = 0; c < 3; ++c) {
        lowest = std::min(lowest, field.radiance(e, Front)[c]);
        highest = std::max(highest, field.radiance(e, Front)[c]);
      }
    EXPECT_GT(lowest, 2.0 * (1.0 - 0.005));
    EXPECT_LT(highest, 2.0 * (1.0 + 0.005));
  }
}
