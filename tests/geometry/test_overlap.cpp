#include "geometry/overlap.h"

#include <gtest/gtest.h>

namespace {

using vlf::Bounds;
using vlf::Scene;

// A floor square y = 0 over x, z in [-50, 50] and a wall square x = 10 over
// y in [0, 50], z in [-50, 50]: two triangles each.
Scene floorAndWall() {
  Scene scene;
  scene.positions = {{-50, 0, -50}, {50, 0, -50}, {50, 0, 50}, {-50, 0, 50},
                     {10, 0, -50},  {10, 50, -50}, {10, 50, 50}, {10, 0, 50}};
  scene.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}};
  scene.triangleMaterial = {0, 0, 0, 0};
  scene.materials = {vlf::Material{"grey", glm::dvec3(0.5), glm::dvec3(0.0)}};
  return scene;
}

Bounds unitBoxAt(const glm::dvec3& lower) { return {lower, lower + 1.0}; }

const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0); // in z = 0

TEST(BoxOverlapsTriangle, WhenTheTriangleCrossesTheBox) {
  EXPECT_TRUE(vlf::boxOverlapsTriangle({{0.1, 0.1, -0.1}, {0.2, 0.2, 0.1}}, a, b, c));
  // A box holding the whole triangle, and one inside the triangle's span
  // that its plane cuts.
  EXPECT_TRUE(vlf::boxOverlapsTriangle({{-1, -1, -1}, {2, 2, 1}}, a, b, c));
  EXPECT_TRUE(vlf::boxOverlapsTriangle({{0.4, 0.4, -1}, {0.55, 0.55, 1}}, a, b, c));
}

TEST(BoxOverlapsTriangle, NotWhenAPlaneOrAnEdgeSeparatesThem) {
  EXPECT_FALSE(vlf::boxOverlapsTriangle({{0.1, 0.1, 0.1}, {0.2, 0.2, 0.3}}, a, b, c)); // above the plane
  EXPECT_FALSE(vlf::boxOverlapsTriangle({{2, 0, -1}, {3, 1, 1}}, a, b, c));            // beside, along x
  // Across the slanted edge x + y = 1: only the axis across that edge and
  // the plane's normal separates them, not a box face or the normal alone.
  EXPECT_FALSE(vlf::boxOverlapsTriangle({{0.75, 0.75, -0.05}, {0.85, 0.85, 0.05}}, a, b, c));
  EXPECT_TRUE(vlf::boxOverlapsTriangle({{0.45, 0.45, -0.05}, {0.55, 0.55, 0.05}}, a, b, c));
}

TEST(BoxOverlapsTriangle, NotWhenOnlyTouching) {
  EXPECT_FALSE(vlf::boxOverlapsTriangle({{0.1, 0.1, 0.0}, {0.2, 0.2, 0.5}}, a, b, c));
  EXPECT_FALSE(vlf::boxOverlapsTriangle({{1.0, 0.0, -1}, {2.0, 1.0, 1}}, a, b, c));
}

TEST(TrianglesEntered, ABoxRestingOnTheFloorEntersNothing) {
  const Scene scene = floorAndWall();
  EXPECT_TRUE(vlf::trianglesEntered(scene, unitBoxAt({2, 0, 0})).empty());
  // Rounding below the floor is still resting on it.
  EXPECT_TRUE(vlf::trianglesEntered(scene, unitBoxAt({2, -1e-9, 0})).empty());
  EXPECT_EQ(vlf::trianglesEntered(scene, unitBoxAt({2, -0.5, 0})).size(), 1u);
  // Across the floor's diagonal x = z: both its triangles.
  EXPECT_EQ(vlf::trianglesEntered(scene, unitBoxAt({-0.5, -0.5, -0.5})).size(), 2u);
  // Across the wall, where its diagonal runs: both its triangles.
  const std::vector<std::size_t> wall = vlf::trianglesEntered(scene, unitBoxAt({9.5, 1, -48.5}));
  EXPECT_EQ(wall, (std::vector<std::size_t>{2, 3}));
}

TEST(FreeFraction, AMoveStopsWhereTheBoxMeetsTheWall) {
  const Scene scene = floorAndWall();
  const Bounds box = unitBoxAt({2, 0, 0}); // upper x 3: 7 from the wall
  const glm::dvec3 move(20, 0, 0);
  const double t = vlf::freeFraction(scene, [&](double s) { return vlf::sweep(box, s * move); }, {});
  EXPECT_NEAR(t, 7.0 / 20.0, 1e-5);
  // Sliding along the floor it rests on is free.
  const glm::dvec3 slide(-20, 0, 30);
  EXPECT_EQ(vlf::freeFraction(scene, [&](double s) { return vlf::sweep(box, s * slide); }, {}), 1.0);
  // Down into the floor: at once.
  const glm::dvec3 down(0, -5, 0);
  EXPECT_LT(vlf::freeFraction(scene, [&](double s) { return vlf::sweep(box, s * down); }, {}), 1e-4);
}

TEST(FreeFraction, AFastMoveDoesNotJumpThroughAThinWall) {
  const Scene scene = floorAndWall();
  const Bounds box = unitBoxAt({2, 1, 0});
  const glm::dvec3 move(100, 0, 0); // would end well past the wall
  EXPECT_NEAR(vlf::freeFraction(scene, [&](double s) { return vlf::sweep(box, s * move); }, {}), 0.07, 1e-5);
}

TEST(FreeFraction, TrianglesAlreadyEnteredDoNotHoldTheBox) {
  const Scene scene = floorAndWall();
  const Bounds box = unitBoxAt({9.5, 1, -0.5}); // in the wall
  const std::vector<std::size_t> entered = vlf::trianglesEntered(scene, box);
  const glm::dvec3 out(-5, 0, 0);
  auto along = [&](const glm::dvec3& move) { return [&, move](double s) { return vlf::sweep(box, s * move); }; };
  EXPECT_EQ(vlf::freeFraction(scene, along(out), {}), 0.0);
  EXPECT_EQ(vlf::freeFraction(scene, along(out), entered), 1.0);
  // but the floor still does (to the margin, 1e-6 of the scene's diagonal
  // of 150, over the move's 2 downwards).
  EXPECT_NEAR(vlf::freeFraction(scene, along({-5, -2, 0}), entered), 0.5, 1e-4);
}

} // namespace
