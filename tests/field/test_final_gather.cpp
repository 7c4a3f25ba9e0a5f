#include "field/final_gather.h"

#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace vlf;

namespace {

// The furnace box (walls emitting 1, reflecting nothing) around a black
// sphere tessellated far below the ray spacing (level 5: at radius 0.2,
// facets of 7 mm, rays 54 mm apart). As a triangle soup (no vertex shared),
// no two facets are neighbours, so each stays an element of its own.
Scene blackSphereInAFurnace(bool soup, double radius = 0.2) {
  Scene scene = scenes::furnaceBox(0.0, 1.0);
  const Scene sphere = makeSphere(5);
  const auto base = std::uint32_t(scene.positions.size()), material = std::uint32_t(scene.materials.size());
  scene.materials.push_back({"black", glm::dvec3(0.0), glm::dvec3(0.0)});
  const auto placed = [&](const glm::dvec3& p) { return glm::dvec3(0.5) + radius * p; };
  if (!soup)
    for (const glm::dvec3& p : sphere.positions) scene.positions.push_back(placed(p));
  for (const glm::uvec3& t : sphere.triangles) {
    if (soup) {
      const auto first = std::uint32_t(scene.positions.size());
      for (int k = 0; k < 3; ++k) scene.positions.push_back(placed(sphere.positions[t[k]]));
      scene.triangles.push_back({first, first + 1, first + 2});
    } else {
      scene.triangles.push_back(t + glm::uvec3(base));
    }
    scene.triangleMaterial.push_back(material);
  }
  return scene;
}

// A grid of k x k squares (2 k^2 triangles) of side `size` at height y,
// facing up or down, with material m.
void addTiledSquare(Scene& scene, double size, int k, double y, bool up, std::uint32_t m) {
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const double x0 = size * i / k, x1 = size * (i + 1) / k, z0 = size * j / k, z1 = size * (j + 1) / k;
      if (up) scenes::addQuad(scene, {x0, y, z0}, {x0, y, z1}, {x1, y, z1}, {x1, y, z0}, m);
      else scenes::addQuad(scene, {x0, y, z0}, {x1, y, z0}, {x1, y, z1}, {x0, y, z1}, m);
    }
}

} // namespace

// Uniform radiance 1 from every wall, and nothing from the sphere: every
// facet's gathered irradiance is pi, unless a ray beside it takes the
// sphere itself, black, for its source.
TEST(FinalGather, ASphereFinerThanTheRaysGathersTheFurnaceAndNotItself) {
  const Scene scene = blackSphereInAFurnace(true);
  FieldParameters p = fields::parameters(300, 32, 0.25, 1e-6);
  p.directSamples = 0; // the field carries the walls' emission
  const LightField field = fields::build(scene, p);
  std::size_t gathered = 0;
  double worst = 0.0, sum = 0.0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    if (field.elements.parent(e) < 12 || field.transport->crossings[e] >= finalGatherBelow) continue; // facets are all small
    const double E = field.solution.irradiance[sideIndex(e, Front)].x;
    worst = std::max(worst, std::abs(E - std::numbers::pi));
    sum += E;
    ++gathered;
  }
  ASSERT_GT(gathered, field.elements.size() / 2); // nearly every facet is gathered
  EXPECT_NEAR(sum / double(gathered), std::numbers::pi, 5e-3 * std::numbers::pi); // 9% low with the planes through the centres
  EXPECT_LT(worst, 0.06 * std::numbers::pi); // 4.2% here, 22% with the planes through the centres
}

// Such a sphere with its vertices shared, twice as large, under rays half as
// far apart: its facets join clusters (3-degree caps), most of which the
// rays cross often enough to need no gather. Their irradiance is still the
// furnace's, and none reaches their back, inside the sphere: a ray's chord
// under a cap, entering and leaving one cluster, has one end on the side its
// normal does not face, which with 20-degree caps and no flatness bound put
// 2.5% of a cluster's light on its back. (A gathered element's back reads light from beside the
// sphere through the rays around it, so only the solved ones are asked.)
TEST(FinalGather, ASphereOfClustersSeesTheFurnaceWithoutGathering) {
  const Scene scene = blackSphereInAFurnace(false, 0.4);
  FieldParameters p = fields::parameters(300, 64, 0.25, 1e-6);
  p.directSamples = 0;
  const LightField field = fields::build(scene, p);
  ASSERT_LT(field.elements.size(), (scene.triangleCount() - 12) / 5); // 20480 facets in 2902 clusters
  double area = 0.0, solvedArea = 0.0, worst = 0.0, worstBack = 0.0;
  for (std::uint32_t e = 0; e < field.elements.size(); ++e) {
    if (field.elements.parent(e) < 12) continue; // the walls
    area += field.elements.area(e);
    worst = std::max(worst, std::abs(field.solution.irradiance[sideIndex(e, Front)].x - std::numbers::pi));
    if (field.transport->crossings[e] < finalGatherBelow) continue;
    solvedArea += field.elements.area(e);
    worstBack = std::max(worstBack, field.solution.irradiance[sideIndex(e, Back)].x);
  }
  EXPECT_GT(solvedArea, 0.5 * area);
  EXPECT_LT(worst, 0.01 * std::numbers::pi);
  EXPECT_LT(worstBack, 0.01 * std::numbers::pi);
}

TEST(FinalGather, PatchesFollowTheAreaAndKeepToOneSurface) {
  Scene scene;
  scene.materials.push_back({"grey", glm::dvec3(0.5), glm::dvec3(0.0)});
  const double size = 1.0, cell = 0.1;
  addTiledSquare(scene, size, 50, 0.0, true, 0);          // 5000 facets facing up
  addTiledSquare(scene, size, 50, 0.0, false, 0);         // their back-to-back copy facing down
  addTiledSquare(scene, size, 50, cell / 2, true, 0);     // and a sheet half a cell above
  const ElementMesh elements(scene, 1.0, ElementUse::Lattice);
  const std::vector<std::uint32_t> uncrossed(elements.size(), 0);
  const GatherPatches patches = gatherPatches(scene, elements, uncrossed, cell);
  ASSERT_EQ(patches.members.size(), elements.size());
  // 10 x 10 cells a sheet (a lattice from the lower corner can split each
  // row of cells in two): at most 2 x 2 times that, far fewer than facets.
  EXPECT_GE(patches.size(), 300u);
  EXPECT_LE(patches.size(), 3u * 400u);
  for (std::size_t q = 0; q < patches.size(); ++q) {
    const GatherPatches::Patch& patch = patches.patches[q];
    for (std::uint32_t e : patches.elementsOf(q)) {
      const glm::dvec3 c = elements.centroid(scene, e);
      ASSERT_GT(glm::dot(scene.normal(elements.parent(e)), patch.normal), 0.999) << q;
      ASSERT_LT(std::abs(glm::dot(c - patch.centre, patch.normal)), cell / 4) << q;
      ASSERT_LT(glm::length(c - patch.centre), std::sqrt(3.0) * cell) << q;
    }
    EXPECT_NEAR(patch.above, 0.0, 1e-12);
    EXPECT_NEAR(patch.below, 0.0, 1e-12);
  }
}

// Facets of area 1/32, half a square of side 0.25: in cells of 0.1 only an
// uncrossed one is gathered; in cells of 0.5 (a quarter, 1/16), a thinly
// crossed one too.
TEST(FinalGather, WellCrossedAndLargeElementsKeepTheirOwnLight) {
  Scene scene;
  scene.materials.push_back({"grey", glm::dvec3(0.5), glm::dvec3(0.0)});
  addTiledSquare(scene, 1.0, 4, 0.0, true, 0);
  const ElementMesh elements(scene, 1.0, ElementUse::Lattice);
  std::vector<std::uint32_t> crossings(elements.size(), finalGatherBelow);
  crossings[3] = finalGatherBelow - 1;
  crossings[5] = 0;
  EXPECT_EQ(gatherPatches(scene, elements, crossings, 0.1).members, std::vector<std::uint32_t>{5});
  EXPECT_EQ(gatherPatches(scene, elements, crossings, 0.5).members, (std::vector<std::uint32_t>{3, 5}));
}
