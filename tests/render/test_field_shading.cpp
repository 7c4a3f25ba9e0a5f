#include "render/field_shading.h"

#include "util/error.h"
#include "geometry/obj_loader.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <vector>

using namespace vlf;
using namespace vlf::fields;

namespace {

// The surface point where a ray from `origin` along `direction` lands.
SurfacePoint pointHit(const Scene& scene, const EmbreeScene& embree, const glm::dvec3& origin, const glm::dvec3& direction) {
  const auto hit = embree.intersect(origin, glm::normalize(direction), 0.0, 1e30);
  EXPECT_TRUE(hit.has_value());
  if (!hit) return {};
  const glm::dvec3 p = (1.0 - hit->u - hit->v) * scene.vertex(hit->triangle, 0) + hit->u * scene.vertex(hit->triangle, 1) +
                       hit->v * scene.vertex(hit->triangle, 2);
  return {hit->triangle, hit->u, hit->v, p};
}

glm::dvec3 linear(const glm::dvec3& x, double offset) { return glm::dvec3(offset + 0.3 * x.x - 0.2 * x.z, 2.0 + x.x, 1.0 + x.z); }

} // namespace

TEST(FieldShading, ElementsModeReproducesALinearRadianceAcrossTheDiagonalAndUpToTheEdges) {
  // Floor [-1, 1]^2 (two triangles sharing a diagonal) under a small emitter.
  const Scene scene = scenes::squareEmitterOverFloor(0.2, 0.5, 1.0, 1.0);
  LightField field = build(scene, parameters(108, 32, 0.25));
  // Give every element side a radiance and an indirect irradiance linear in its centroid.
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    const glm::dvec3 c = field.elements.centroid(scene, e);
    field.solution.radiance[sideIndex(e, Front)] = linear(c, 1.0);
    field.solution.radiance[sideIndex(e, Back)] = linear(c, 5.0);
    for (Side side : {Front, Back}) {
      field.solution.directIrradiance[sideIndex(e, side)] = glm::dvec3(0.25);
      field.solution.irradiance[sideIndex(e, side)] = glm::dvec3(0.25) + linear(c, side == Front ? 3.0 : 4.0);
    }
  }
  const FieldShading shading(scene, field);
  const EmbreeScene embree(scene);
  // The area-weighted mean of a linear function over the elements around a
  // vertex is its value at the vertex when they surround it symmetrically: at
  // every vertex off the floor's border, including those on the diagonal. On
  // the border the mean is moved along the fitted gradient, which is exact
  // for a linear function. Barycentric interpolation then reproduces the
  // function everywhere (lattice spacing 2/9 here), up to the floor's edges
  // and corners, where the mean alone would be a third of a cell inside.
  int checked = 0;
  for (double x = -0.99; x <= 0.99; x += 0.06)
    for (double z = -0.99; z <= 0.99; z += 0.06) {
      const SurfacePoint p = pointHit(scene, embree, {x, 0.1, z}, {0, -1, 0});
      ASSERT_LT(p.triangle, 2u);
      const glm::dvec3 at(x, 0, z);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(shading.smoothRadiance(p, Front)[c], linear(at, 1.0)[c], 1e-5) << x << " " << z;
        EXPECT_NEAR(shading.smoothRadiance(p, Back)[c], linear(at, 5.0)[c], 1e-5) << x << " " << z;
        EXPECT_NEAR(shading.smoothIndirectIrradiance(p, Front)[c], linear(at, 3.0)[c], 1e-5) << x << " " << z;
        EXPECT_NEAR(shading.smoothIndirectIrradiance(p, Back)[c], linear(at, 4.0)[c], 1e-5) << x << " " << z;
      }
      ++checked;
    }
  EXPECT_GT(checked, 1000);
}

TEST(FieldShading, ElementsModeIsContinuousAcrossTheCornellFloorDiagonal) {
  const Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  const LightField field = build(scene, parameters(108, 32, scene.bounds().radius() / 8.0));
  const FieldShading shading(scene, field);
  const EmbreeScene embree(scene);
  // The floor is the quad v1 v2 v3 v4 split along v1-v3. A line across that
  // diagonal, clear of the blocks, sampled every 2 mm over 120 mm (elements
  // are about 60 mm).
  const glm::dvec3 v1(552.8, 0, 0), v3(0, 0, 559.2);
  const glm::dvec3 onDiagonal = v1 + 0.85 * (v3 - v1);
  const glm::dvec3 across = glm::normalize(glm::cross(v3 - v1, glm::dvec3(0, 1, 0)));
  std::vector<double> smooth, raw;
  std::vector<std::uint32_t> triangle;
  const int samples = 61;
  for (int k = 0; k < samples; ++k) {
    const glm::dvec3 x = onDiagonal + (2.0 * k - 60.0 + 1.0) * across; // never exactly on the diagonal
    const SurfacePoint p = pointHit(scene, embree, x + glm::dvec3(0, 1, 0), {0, -1, 0});
    smooth.push_back(shading.smoothRadiance(p, Front).x);
    raw.push_back(field.radiance(field.elements.elementAt(p.triangle, p.u, p.v), Front).x);
    triangle.push_back(p.triangle);
  }
  ASSERT_EQ(triangle.front(), triangle.back() ^ 1u) << "the line must cross from one floor triangle to the other";
  double jumpAtDiagonal = 0.0, largestElsewhere = 0.0, largestRawStep = 0.0;
  for (int k = 0; k + 1 < samples; ++k) {
    const double step = std::abs(smooth[k + 1] - smooth[k]);
    if (triangle[k] != triangle[k + 1]) jumpAtDiagonal = step;
    else largestElsewhere = std::max(largestElsewhere, step);
    largestRawStep = std::max(largestRawStep, std::abs(raw[k + 1] - raw[k]));
  }
  // Continuous: the step over the diagonal is a step of the gradient, as
  // elsewhere (it is a kink at most), not a seam.
  EXPECT_LE(jumpAtDiagonal, 2.0 * largestElsewhere);
  // A seam would be of the size of the raw element values' steps at element edges.
  EXPECT_GT(largestRawStep, 10.0 * largestElsewhere);
}

// The tiled floor (scenes::tiledFloorUnderLamp, 3200 triangles) with elements
// of 0.5: the tiles form clusters. With each element's radiance linear in its
// centroid, the shading inside a cluster is its value, and it runs smoothly
// from cluster to cluster along a line across the floor: each triangle is
// shaded from its own corners, so the step between clusters is spread over
// the triangles at their border rather than left at it.
TEST(FieldShading, ElementsModeShadesEachTriangleOfAClusterFromItsCorners) {
  const int k = 40;
  const Scene scene = scenes::tiledFloorUnderLamp(k);
  LightField field = build(scene, parameters(108, 32, 0.5));
  ASSERT_GT(field.elements.clusters(), 20u);
  for (std::uint32_t e = 0; e < field.elements.size(); ++e)
    for (Side side : {Front, Back}) field.solution.radiance[sideIndex(e, side)] = linear(field.elements.centroid(scene, e), 1.0);
  const FieldShading shading(scene, field);
  const EmbreeScene embree(scene);
  // Inside: a triangle whose corners touch only its own cluster's triangles.
  std::vector<std::uint32_t> clusterOf(scene.triangleCount());
  for (std::uint32_t e = 0; e < field.elements.size(); ++e)
    for (const std::uint32_t t : field.elements.triangles(e)) clusterOf[t] = e;
  std::vector<std::set<std::uint32_t>> aroundVertex(scene.positions.size());
  for (std::uint32_t t = 0; t < scene.triangleCount(); ++t)
    for (int c = 0; c < 3; ++c) aroundVertex[scene.triangles[t][c]].insert(clusterOf[t]);
  int inside = 0;
  for (std::uint32_t t = 0; t < 2 * k * k; ++t) {
    bool interior = true;
    for (int c = 0; c < 3; ++c) interior &= aroundVertex[scene.triangles[t][c]].size() == 1;
    if (!interior) continue;
    ++inside;
    const glm::dvec3 centre = (scene.vertex(t, 0) + scene.vertex(t, 1) + scene.vertex(t, 2)) / 3.0;
    const SurfacePoint p{t, 1.0 / 3, 1.0 / 3, centre};
    // Up to the gradient step of corners whose rings are lopsided (at most
    // 0.37% here; 3.3% when a triangle reads its cluster's first one's corners).
    ASSERT_NEAR(shading.smoothRadiance(p, Front).x, field.radiance(clusterOf[t], Front).x, 1e-2) << "triangle " << t;
  }
  EXPECT_GT(inside, 200);
  // Across: the largest step between samples 0.01 apart is a fraction of
  // the largest step of the clusters' own values there.
  double largest = 0.0, largestRaw = 0.0;
  std::optional<glm::dvec2> last;
  for (double x = -0.9; x <= 0.9; x += 0.01) {
    const SurfacePoint p = pointHit(scene, embree, {x, 0.5, 0.3 * x + 0.013}, {0, -1, 0});
    const glm::dvec2 value(shading.smoothRadiance(p, Front).x, field.radiance(clusterOf[p.triangle], Front).x);
    if (last) {
      largest = std::max(largest, std::abs(value.x - last->x));
      largestRaw = std::max(largestRaw, std::abs(value.y - last->y));
    }
    last = value;
  }
  EXPECT_GT(largestRaw, 0.03);
  EXPECT_LT(largest, 0.5 * largestRaw);
}

TEST(FieldShading, HybridDirectLightIsExactUnderASquareEmitter) {
  // A grey floor lit by a black-backed emitter: all the floor receives is direct.
  Scene scene = scenes::squareEmitterOverFloor(0.5, 0.5, 2.0, 1.0);
  const double rho = 0.5;
  scene.materials[0].reflectance = glm::dvec3(rho);
  const LightField field = build(scene, parameters(108, 32, 0.25));
  const FieldShading shading(scene, field);
  const EmbreeScene embree(scene);
  const SurfacePoint centre = pointHit(scene, embree, {0, 0.1, 0}, {0, -1, 0});
  const glm::dvec3 toEye = glm::normalize(glm::dvec3(0.3, 1, 0.2));
  SampleRandom random(1, 2);
  const glm::dvec3 L = shading.radiance(embree, centre, toEye, {FieldMode::Hybrid, 256 * 256}, random);
  const double expected = rho / std::numbers::pi * scenes::squareEmitterIrradiance(0.5, 0.5, 2.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(L[c], expected, 0.005 * expected);
  // The emitter shows Le from the front only, and its (black) back nothing.
  const SurfacePoint light = pointHit(scene, embree, {0.1, 0.1, 0.1}, {0, 1, 0});
  EXPECT_EQ(shading.radiance(embree, light, {0, -1, 0}, {}, random), glm::dvec3(2.0));
  const SurfacePoint lightBack = pointHit(scene, embree, {0.1, 0.9, 0.1}, {0, -1, 0});
  EXPECT_EQ(shading.radiance(embree, lightBack, {0, 1, 0}, {}, random), glm::dvec3(0.0));
}

TEST(FieldShading, LookupReadsTheRadianceOfTheSideFacingTheEye) {
  // Element sides of different radiance: the lookup must return the front's
  // from above and the back's from below, at any view angle.
  Scene scene = scenes::squareEmitterOverFloor(0.2, 0.5, 1.0, 1.0);
  LightField field = build(scene, parameters(108, 32, 0.25));
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    field.solution.radiance[sideIndex(e, Front)] = glm::dvec3(3.0);
    field.solution.radiance[sideIndex(e, Back)] = glm::dvec3(7.0);
  }
  const FieldShading shading(scene, field);
  const EmbreeScene embree(scene);
  const SurfacePoint p = pointHit(scene, embree, {0.6, 0.1, -0.3}, {0, -1, 0});
  for (const glm::dvec3& view : {glm::dvec3(0, 1, 0), glm::dvec3(0.7, 0.5, 0.1), glm::dvec3(-0.2, 0.3, -0.9)}) {
    EXPECT_NEAR(shading.lookupRadiance(p, glm::normalize(view)).y, 3.0, 1e-12);
    EXPECT_NEAR(shading.lookupRadiance(p, -glm::normalize(view)).y, 7.0, 1e-12);
  }
}

// The three passes advance the progress to its end, the parts of the cells
// cut along the blocks' contacts included; quiet shows nothing.
TEST(FieldShading, PreparationShowsProgressToTheEnd) {
  const Scene scene = loadObj(VLF_DATA_DIR "/scenes/cornell-box.obj", true);
  const LightField field = build(scene, parameters(108, 32, scene.bounds().radius() / 8.0));
  ASSERT_GT(field.elements.size(), field.elements.latticeCells());
  testing::internal::CaptureStderr();
  { const FieldShading shading(scene, field, /*quiet=*/false); }
  const std::string shown = testing::internal::GetCapturedStderr();
  EXPECT_NE(shown.find("preparing the shading (3 passes): done, "), std::string::npos) << shown;
  testing::internal::CaptureStderr();
  { const FieldShading shading(scene, field); }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(FieldShading, RefusesAFieldOfAnotherScene) {
  const Scene scene = scenes::squareEmitterOverFloor(0.2, 0.5, 1.0, 1.0);
  const LightField field = build(scene, parameters(108, 32, 0.25));
  const Scene other = scenes::squareEmitterOverFloor(0.3, 0.5, 1.0, 1.0);
  EXPECT_THROW(FieldShading(other, field), InputError);
}
