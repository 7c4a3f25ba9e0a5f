#include "geometry/scene.h"

#include "util/error.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace {

using vlf::Material;
using vlf::Scene;

// Two triangles: a unit right triangle in z = 0 (counter-clockwise from +z,
// grey) and one in x = 5 (emitting).
Scene twoTriangles() {
  Scene scene;
  scene.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {5, 2, 0}, {5, 0, 2}};
  scene.triangles = {{0, 1, 2}, {3, 4, 5}};
  scene.triangleMaterial = {0, 1};
  scene.materials = {Material{"grey", glm::dvec3(0.5), glm::dvec3(0.0)},
                     Material{"lamp", glm::dvec3(0.1), glm::dvec3(3.0, 2.0, 1.0)}};
  return scene;
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance = 1e-12) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

std::string inputErrorOf(Scene& scene, const std::string& source) {
  try {
    vlf::dropDegenerateTriangles(scene, source);
  } catch (const vlf::InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

TEST(Scene, AreaOfTriangles) {
  const Scene scene = twoTriangles();
  EXPECT_DOUBLE_EQ(scene.area(0), 0.5);
  EXPECT_DOUBLE_EQ(scene.area(1), 2.0);
}

TEST(Scene, NormalFollowsCounterClockwiseWinding) {
  Scene scene = twoTriangles();
  expectNear(scene.normal(0), {0, 0, 1});
  expectNear(scene.normal(1), {1, 0, 0});
  std::swap(scene.triangles[0][1], scene.triangles[0][2]); // now clockwise from +z
  expectNear(scene.normal(0), {0, 0, -1});
}

TEST(Scene, BoundsCoverTheTrianglesOnly) {
  Scene scene = twoTriangles();
  scene.positions.push_back({100, 100, 100}); // referenced by no triangle
  const vlf::Bounds bounds = scene.bounds();
  expectNear(bounds.lower, {0, 0, 0});
  expectNear(bounds.upper, {5, 2, 2});
  expectNear(bounds.centre(), {2.5, 1, 1});
  EXPECT_DOUBLE_EQ(bounds.radius(), 0.5 * std::sqrt(25.0 + 4.0 + 4.0));
}

TEST(Scene, BoundsOfEmptySceneAreZero) {
  const vlf::Bounds bounds = Scene{}.bounds();
  expectNear(bounds.lower, {0, 0, 0});
  expectNear(bounds.upper, {0, 0, 0});
}

TEST(Scene, HasEmitterOnlyWhenATriangleUsesAnEmittingMaterial) {
  Scene scene = twoTriangles();
  EXPECT_TRUE(scene.hasEmitter());
  scene.triangleMaterial[1] = 0; // the lamp material is now unused
  EXPECT_FALSE(scene.hasEmitter());
  scene.materials[0].emission = {0.0, 0.0, 0.5};
  EXPECT_TRUE(scene.hasEmitter());
}

TEST(Scene, HashIsEqualForEqualScenes) { EXPECT_EQ(twoTriangles().hash(), twoTriangles().hash()); }

TEST(Scene, HashChangesWithGeometryAndMaterials) {
  const std::uint64_t original = twoTriangles().hash();
  Scene moved = twoTriangles();
  moved.positions[2].y += 1e-9;
  EXPECT_NE(moved.hash(), original);
  Scene recoloured = twoTriangles();
  recoloured.materials[0].reflectance.g = 0.51;
  EXPECT_NE(recoloured.hash(), original);
  Scene brighter = twoTriangles();
  brighter.materials[1].emission.b = 1.5;
  EXPECT_NE(brighter.hash(), original);
  Scene reassigned = twoTriangles();
  reassigned.triangleMaterial = {1, 0};
  EXPECT_NE(reassigned.hash(), original);
  Scene rewound = twoTriangles();
  std::swap(rewound.triangles[0][1], rewound.triangles[0][2]);
  EXPECT_NE(rewound.hash(), original);
}

TEST(Scene, HashIgnoresMaterialNamesAndTheSignOfZero) {
  const std::uint64_t original = twoTriangles().hash();
  Scene renamed = twoTriangles();
  renamed.materials[0].name = "gray";
  EXPECT_EQ(renamed.hash(), original);
  Scene negativeZero = twoTriangles();
  negativeZero.positions[0] = {-0.0, -0.0, -0.0};
  EXPECT_EQ(negativeZero.hash(), original);
}

// Field files are tied to the hash: it must not change between builds or
// platforms. The value is FNV-1a-64 of the documented little-endian layout
// (counts as u64, coordinates and colours as f64, indices as u32), computed
// outside this code; change it only on purpose.
TEST(Scene, HashIsStable) { EXPECT_EQ(twoTriangles().hash(), 0xe923344742349b76ull); }

TEST(Scene, AppendOffsetsIndicesAndMaterials) {
  Scene scene = twoTriangles();
  const Scene other = twoTriangles();
  scene.append(other, glm::translate(glm::dmat4(1.0), glm::dvec3(10, 0, 0)));
  ASSERT_EQ(scene.triangleCount(), 4u);
  ASSERT_EQ(scene.positions.size(), 12u);
  ASSERT_EQ(scene.materials.size(), 4u);
  EXPECT_EQ(scene.triangles[2], glm::uvec3(6, 7, 8));
  EXPECT_EQ(scene.triangles[3], glm::uvec3(9, 10, 11));
  EXPECT_EQ(scene.triangleMaterial[2], 2u);
  EXPECT_EQ(scene.triangleMaterial[3], 3u);
  EXPECT_EQ(scene.material(3).name, "lamp");
  expectNear(scene.vertex(2, 1), {11, 0, 0});
  expectNear(scene.normal(2), {0, 0, 1});
  EXPECT_DOUBLE_EQ(scene.area(3), 2.0);
}

TEST(Scene, AppendWithMirrorKeepsTheFrontSide) {
  Scene scene;
  scene.append(twoTriangles(), glm::scale(glm::dmat4(1.0), glm::dvec3(1, 1, -1)));
  // Mirrored in z, the z = 0 triangle keeps its corners but its front side,
  // +z before, is now -z: keeping the winding alone would have left it at +z.
  expectNear(scene.normal(0), {0, 0, -1});
  expectNear(scene.normal(1), {1, 0, 0});
}

TEST(DropDegenerateTriangles, DropsZeroAreaAndKeepsMaterialsAligned) {
  Scene scene = twoTriangles();
  scene.positions.push_back({2, 0, 0});
  scene.triangles.insert(scene.triangles.begin() + 1, {{0, 1, 6}, {1, 1, 2}}); // collinear, repeated corner
  scene.triangleMaterial.insert(scene.triangleMaterial.begin() + 1, {1, 1});
  EXPECT_EQ(vlf::dropDegenerateTriangles(scene, "test"), 2u);
  ASSERT_EQ(scene.triangleCount(), 2u);
  EXPECT_EQ(scene.triangles[1], glm::uvec3(3, 4, 5));
  EXPECT_EQ(scene.triangleMaterial[0], 0u);
  EXPECT_EQ(scene.triangleMaterial[1], 1u);
}

TEST(DropDegenerateTriangles, DropsTrianglesWithNonFiniteCorners) {
  Scene scene = twoTriangles();
  scene.positions.push_back({std::numeric_limits<double>::quiet_NaN(), 0, 0});
  scene.positions.push_back({std::numeric_limits<double>::infinity(), 0, 1});
  scene.triangles.push_back({0, 1, 6});
  scene.triangles.push_back({0, 1, 7});
  scene.triangleMaterial.insert(scene.triangleMaterial.end(), {0, 0});
  EXPECT_EQ(vlf::dropDegenerateTriangles(scene, "test"), 2u);
  EXPECT_EQ(scene.triangleCount(), 2u);
}

// A sliver whose area relative to the scene's squared diagonal is `relativeArea`,
// beside a unit triangle, the whole scaled by `scale`.
Scene sliverScene(double relativeArea, double scale) {
  Scene scene = twoTriangles();
  const double diagonal = std::sqrt(25.0 + 4.0 + 4.0);
  // Base 1 along x, height h: area h/2.
  const double height = 2.0 * relativeArea * diagonal * diagonal;
  scene.positions.push_back({0, 0, 1});
  scene.positions.push_back({1, 0, 1});
  scene.positions.push_back({0.5, height, 1});
  scene.triangles.push_back({6, 7, 8});
  scene.triangleMaterial.push_back(0);
  for (glm::dvec3& position : scene.positions) position *= scale;
  return scene;
}

TEST(DropDegenerateTriangles, ThresholdIsRelativeToTheSceneSize) {
  for (double scale : {1e-9, 1.0, 1e9}) {
    Scene noise = sliverScene(1e-16, scale);
    EXPECT_EQ(vlf::dropDegenerateTriangles(noise, "test"), 1u) << "scale " << scale;
    Scene thin = sliverScene(1e-12, scale);
    EXPECT_EQ(vlf::dropDegenerateTriangles(thin, "test"), 0u) << "scale " << scale;
  }
}

TEST(DropDegenerateTriangles, AllDegenerateIsAnInputError) {
  Scene scene;
  scene.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  scene.triangles = {{0, 1, 2}, {0, 0, 1}};
  scene.triangleMaterial = {0, 0};
  scene.materials = {Material{"grey", glm::dvec3(0.5), glm::dvec3(0.0)}};
  EXPECT_EQ(inputErrorOf(scene, "flat.obj"), "flat.obj: all 2 triangles are degenerate (zero area)");
}

TEST(DropDegenerateTriangles, NoTrianglesIsAnInputError) {
  Scene scene;
  EXPECT_EQ(inputErrorOf(scene, "empty.obj"), "empty.obj: no triangles");
}

} // namespace

// A floor quad in two halves, a strip beside it in the same plane, a strip
// 1e-3 of the radius above it, one of another material, and a wall.
Scene floorAndWall() {
  Scene scene;
  scene.positions = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {2, 0, 0}, {2, 0, 1},
                     {0, 0.002, 2}, {1, 0.002, 2}, {0, 0.002, 3}, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  scene.triangles = {{0, 2, 1}, {0, 3, 2}, {1, 2, 5}, {1, 5, 4}, {6, 8, 7}, {1, 5, 4}, {9, 10, 11}};
  scene.triangleMaterial = {0, 0, 0, 0, 0, 1, 0};
  scene.materials = {Material{"floor", glm::dvec3(0.5), glm::dvec3(0.0)},
                     Material{"paint", glm::dvec3(0.2), glm::dvec3(0.0)}};
  return scene;
}

TEST(Scene, PlanarSurfacesJoinOneMaterialInOnePlaneWhereverTheSceneIs) {
  const Scene scene = floorAndWall();
  const std::vector<std::uint32_t> surface = vlf::planarSurfaces(scene);
  ASSERT_EQ(surface.size(), 7u);
  EXPECT_EQ(surface[0], surface[1]); // a quad's halves
  EXPECT_EQ(surface[0], surface[2]); // a strip beside it
  EXPECT_EQ(surface[0], surface[3]);
  EXPECT_NE(surface[4], surface[0]); // a parallel plane a little above
  EXPECT_NE(surface[5], surface[3]); // the same triangle in another material
  EXPECT_NE(surface[6], surface[0]); // a wall
  // Numbered from 0 in the order of each surface's first triangle.
  EXPECT_EQ(surface, (std::vector<std::uint32_t>{0, 0, 0, 0, 1, 2, 3}));
  // The grouping follows the geometry, not its unit or position.
  Scene moved = scene;
  for (glm::dvec3& p : moved.positions) p = 1000.0 * p + glm::dvec3(-3e4, 5e5, 7.0);
  EXPECT_EQ(vlf::planarSurfaces(moved), surface);
}
