#include "geometry/shapes.h"

#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace {

using vlf::Scene;

using vlf::scenes::totalArea;

// Divergence theorem: positive for a closed surface whose normals point out.
double enclosedVolume(const Scene& scene) {
  double volume = 0.0;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t)
    volume += glm::dot(scene.vertex(t, 0), glm::cross(scene.vertex(t, 1), scene.vertex(t, 2))) / 6.0;
  return volume;
}

// Closed and consistently wound: every directed edge occurs once, and its
// reverse once, so every edge is shared by exactly two triangles.
void expectClosedAndConsistentlyWound(const Scene& scene) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directedEdges;
  for (const glm::uvec3& triangle : scene.triangles)
    for (int corner = 0; corner < 3; ++corner) ++directedEdges[{triangle[corner], triangle[(corner + 1) % 3]}];
  for (const auto& [edge, count] : directedEdges) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    const auto reverse = directedEdges.find({edge.second, edge.first});
    EXPECT_TRUE(reverse != directedEdges.end() && reverse->second == 1)
        << "edge " << edge.first << "-" << edge.second << " is not shared by exactly two triangles";
  }
}

void expectOutwardNormals(const Scene& scene) {
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    const glm::dvec3 centroid = (scene.vertex(t, 0) + scene.vertex(t, 1) + scene.vertex(t, 2)) / 3.0;
    EXPECT_GT(glm::dot(scene.normal(t), glm::normalize(centroid)), 0.5) << "triangle " << t;
  }
}

void expectObjectMaterial(const Scene& scene) {
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].name, "object");
  EXPECT_EQ(scene.materials[0].reflectance, glm::dvec3(0.8));
  EXPECT_FALSE(scene.materials[0].emits());
  ASSERT_EQ(scene.triangleMaterial.size(), scene.triangleCount());
  for (std::uint32_t material : scene.triangleMaterial) EXPECT_EQ(material, 0u);
}

TEST(Cube, CountsAndMaterial) {
  const Scene cube = vlf::makeCube();
  EXPECT_EQ(cube.triangleCount(), 12u);
  EXPECT_EQ(cube.positions.size(), 8u);
  expectObjectMaterial(cube);
}

TEST(Cube, IsAClosedUnitCubeAtTheOriginFacingOut) {
  const Scene cube = vlf::makeCube();
  expectClosedAndConsistentlyWound(cube);
  expectOutwardNormals(cube);
  EXPECT_NEAR(totalArea(cube), 6.0, 1e-12);
  EXPECT_NEAR(enclosedVolume(cube), 1.0, 1e-12);
  EXPECT_EQ(cube.bounds().lower, glm::dvec3(-0.5));
  EXPECT_EQ(cube.bounds().upper, glm::dvec3(0.5));
  // Each normal is an axis direction.
  for (std::size_t t = 0; t < cube.triangleCount(); ++t) {
    const glm::dvec3 n = glm::abs(cube.normal(t));
    EXPECT_NEAR(std::max({n.x, n.y, n.z}), 1.0, 1e-12) << "triangle " << t;
  }
}

TEST(Sphere, CountsFollowTheSubdivisions) {
  for (int subdivisions = 0; subdivisions <= 4; ++subdivisions) {
    const Scene sphere = vlf::makeSphere(subdivisions);
    const std::size_t faces = 20u << (2 * subdivisions);
    EXPECT_EQ(sphere.triangleCount(), faces) << subdivisions;
    // Shared vertices: Euler's V - E + F = 2 with E = 3F/2.
    EXPECT_EQ(sphere.positions.size(), faces / 2 + 2) << subdivisions;
  }
  EXPECT_EQ(vlf::makeSphere().triangleCount(), 1280u);
}

TEST(Sphere, IsAClosedUnitSphereAtTheOriginFacingOut) {
  const Scene sphere = vlf::makeSphere(3);
  expectObjectMaterial(sphere);
  expectClosedAndConsistentlyWound(sphere);
  expectOutwardNormals(sphere);
  for (const glm::dvec3& position : sphere.positions) EXPECT_NEAR(glm::length(position), 1.0, 1e-12);
  // Inscribed in the sphere, so slightly smaller.
  const double area = totalArea(sphere), volume = enclosedVolume(sphere);
  EXPECT_LT(area, 4.0 * std::numbers::pi);
  EXPECT_NEAR(area, 4.0 * std::numbers::pi, 0.01 * 4.0 * std::numbers::pi);
  EXPECT_GT(volume, 0.0);
  EXPECT_LT(volume, 4.0 / 3.0 * std::numbers::pi);
  EXPECT_NEAR(volume, 4.0 / 3.0 * std::numbers::pi, 0.02 * 4.0 / 3.0 * std::numbers::pi);
  EXPECT_NEAR(glm::length(sphere.bounds().centre()), 0.0, 1e-12);
}

TEST(Sphere, RejectsSubdivisionsOutOfRange) {
  EXPECT_THROW(vlf::makeSphere(-1), std::invalid_argument);
  EXPECT_THROW(vlf::makeSphere(11), std::invalid_argument);
}

TEST(BuiltinShape, KnowsCubeAndSphere) {
  const std::optional<Scene> cube = vlf::builtinShape("cube"), sphere = vlf::builtinShape("sphere");
  ASSERT_TRUE(cube && sphere);
  EXPECT_EQ(cube->hash(), vlf::makeCube().hash());
  EXPECT_EQ(sphere->hash(), vlf::makeSphere().hash());
  EXPECT_FALSE(vlf::builtinShape("torus"));
  EXPECT_FALSE(vlf::builtinShape("Cube"));
}

} // namespace
