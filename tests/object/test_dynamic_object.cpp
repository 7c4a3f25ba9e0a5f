#include "object/dynamic_object.h"

#include "util/error.h"
#include "scenes_for_tests.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vlf;

namespace {

double sampleAreaSum(const DynamicObject& o) {
  double a = 0.0;
  for (std::size_t s = 0; s < o.sampleCount(); ++s) a += o.sampleArea(s);
  return a;
}

// Two unit quads facing each other across a gap, fronts inwards: an open object.
Scene facingQuads(double gap) {
  Scene s;
  s.materials.push_back({"grey", glm::dvec3(0.5), glm::dvec3(0.0)});
  const double h = gap / 2;
  scenes::addQuad(s, {-0.5, -h, -0.5}, {-0.5, -h, 0.5}, {0.5, -h, 0.5}, {0.5, -h, -0.5}, 0); // normal +y
  scenes::addQuad(s, {-0.5, h, -0.5}, {0.5, h, -0.5}, {0.5, h, 0.5}, {-0.5, h, 0.5}, 0);     // normal -y
  return s;
}

} // namespace

TEST(ObjectTransform, ScalesThenRotatesAboutXThenYThenZThenTranslates) {
  ObjectTransform t;
  t.scale = 2.0;
  t.rotationDegrees = {90, 90, 0};
  t.translation = {10, 20, 30};
  // (0, 1, 0) scaled to (0, 2, 0); about x by 90: (0, 0, 2); about y by 90: (2, 0, 0).
  const glm::dvec3 p = glm::dvec3(t.matrix() * glm::dvec4(0, 1, 0, 1));
  EXPECT_NEAR(p.x, 12.0, 1e-12);
  EXPECT_NEAR(p.y, 20.0, 1e-12);
  EXPECT_NEAR(p.z, 30.0, 1e-12);
  // About z by 90 takes x to y.
  ObjectTransform z;
  z.rotationDegrees = {0, 0, 90};
  const glm::dvec3 q = z.rotation() * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
}

TEST(ObjectTransform, RejectsBadValuesNamingTheParameter) {
  ObjectTransform t;
  t.scale = 0.0;
  try {
    t.validate();
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "scale");
  }
  t.scale = 1.0;
  t.translation.x = std::nan("");
  EXPECT_THROW(t.validate(), InputError);
}

TEST(DynamicObject, SphereSamplesAreItsWeldedVerticesWithRadialNormals) {
  ObjectTransform t;
  t.scale = 0.5;
  t.translation = {1, 2, 3};
  const DynamicObject sphere(makeSphere(3), "sphere", t);
  EXPECT_TRUE(sphere.closed());
  EXPECT_EQ(sphere.sides(), 1);
  // 1280 triangles, 642 vertices; the lattice is not cut at the default spacing.
  EXPECT_EQ(sphere.sampleCount(), 642u);
  EXPECT_NEAR(sphere.radius(), 0.5, 1e-12);
  EXPECT_NEAR(glm::distance(sphere.centre(), glm::dvec3(1, 2, 3)), 0.0, 1e-12);
  EXPECT_NEAR(sampleAreaSum(sphere), scenes::totalArea(sphere.mesh()), 1e-12);
  for (std::size_t s = 0; s < sphere.sampleCount(); ++s) {
    const glm::dvec3 radial = glm::normalize(sphere.samplePosition(s) - glm::dvec3(1, 2, 3));
    EXPECT_GT(glm::dot(sphere.sampleNormal(s), radial), 0.999);
    EXPECT_NEAR(glm::length(sphere.samplePosition(s) - glm::dvec3(1, 2, 3)), 0.5, 1e-12);
  }
}

TEST(DynamicObject, CubeFacesStayFlatAndItsLatticeCoversTheArea) {
  ObjectTransform t;
  t.scale = 2.0;
  t.rotationDegrees = {0, 0, 90};
  const DynamicObject cube(makeCube(), "cube", t);
  EXPECT_TRUE(cube.closed());
  EXPECT_GT(cube.sampleCount(), 6u * 4u); // cut finer than its corners
  EXPECT_NEAR(sampleAreaSum(cube), 24.0, 1e-9);
  // Every sample belongs to one face: its normal is an axis.
  for (std::size_t s = 0; s < cube.sampleCount(); ++s) {
    const glm::dvec3 n = glm::abs(cube.sampleNormal(s));
    EXPECT_NEAR(std::max({n.x, n.y, n.z}), 1.0, 1e-12);
  }
}

TEST(DynamicObject, InterpolationReproducesALinearFunctionOfPosition) {
  const DynamicObject cube(makeCube(), "cube", {}, std::nullopt, 0.2);
  const auto f = [](const glm::dvec3& p) { return 1.0 + 2.0 * p.x - 0.5 * p.y + 0.25 * p.z; };
  const Scene& mesh = cube.mesh();
  for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t)
    for (double u = 0.05; u < 1.0; u += 0.15)
      for (double v = 0.05; u + v < 1.0; v += 0.15) {
        const glm::dvec3 p = (1 - u - v) * mesh.vertex(t, 0) + u * mesh.vertex(t, 1) + v * mesh.vertex(t, 2);
        const DynamicObject::Interpolation in = cube.interpolation(t, u, v);
        double value = 0.0, weights = 0.0;
        for (int k = 0; k < 3; ++k) {
          value += in.weight[k] * f(cube.samplePosition(in.sample[k]));
          weights += in.weight[k];
        }
        EXPECT_NEAR(weights, 1.0, 1e-12);
        EXPECT_NEAR(value, f(p), 1e-9);
      }
}

TEST(DynamicObject, AnOpenMeshShowsBothSides) {
  const DynamicObject quads(facingQuads(0.3), "quads");
  EXPECT_FALSE(quads.closed());
  EXPECT_EQ(quads.sides(), 2);
}

TEST(DynamicObject, MovingRebuildsItsRayScene) {
  DynamicObject sphere(makeSphere(2), "sphere");
  EXPECT_TRUE(sphere.embree().occluded({0, 0, -5}, {0, 0, 1}, 0.0, 10.0));
  ObjectTransform t;
  t.translation = {3, 0, 0};
  sphere.moveTo(t);
  EXPECT_FALSE(sphere.embree().occluded({0, 0, -5}, {0, 0, 1}, 0.0, 10.0));
  const auto hit = sphere.embree().intersect({3, 0, -5}, {0, 0, 1}, 0.0, 10.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->t, 4.0, 0.01);
  EXPECT_NEAR(sphere.centre().x, 3.0, 1e-12);
}

TEST(DynamicObject, ColourReplacesTheReflectance) {
  const DynamicObject cube(makeCube(), "cube", {}, glm::dvec3(0.1, 0.2, 0.3));
  for (std::size_t s = 0; s < cube.sampleCount(); ++s) EXPECT_EQ(cube.sampleReflectance(s), glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_THROW(DynamicObject(makeCube(), "cube", {}, glm::dvec3(0.5, 1.0, 0.5)), InputError);
}

TEST(DynamicObject, SaysWhetherItEmits) {
  // Only the field mode carries an object's own light (object/placement.h
  // refuses the other modes for it).
  Scene lamp = facingQuads(0.2);
  EXPECT_FALSE(DynamicObject(lamp, "quads.obj").emits());
  lamp.materials[0].emission = glm::dvec3(1.0);
  EXPECT_TRUE(DynamicObject(lamp, "lamp.obj").emits());
}

TEST(DynamicObject, PlacedAfterTheStaticTriangles) {
  const Scene room = scenes::furnaceBox(0.5, 1.0, 4.0);
  ObjectTransform t;
  t.translation = {2, 2, 2};
  const DynamicObject cube(makeCube(), "cube", t);
  const Scene combined = placeObject(room, cube);
  ASSERT_EQ(combined.triangleCount(), room.triangleCount() + 12);
  for (std::size_t k = 0; k < room.triangleCount(); ++k) EXPECT_EQ(combined.vertex(k, 0), room.vertex(k, 0));
  EXPECT_EQ(combined.vertex(room.triangleCount(), 0), cube.mesh().vertex(0, 0));
}

TEST(DynamicObject, KnowsWhetherItIsConvex) {
  EXPECT_TRUE(DynamicObject(makeSphere(3), "sphere").convex());
  EXPECT_TRUE(DynamicObject(makeCube(), "cube").convex());
  EXPECT_FALSE(DynamicObject(facingQuads(0.3), "quads").convex()); // open
  // Two cubes side by side, closed but not convex as a whole.
  Scene pair = makeCube();
  glm::dmat4 shift(1.0);
  shift[3] = glm::dvec4(2, 0, 0, 1);
  pair.append(makeCube(), shift);
  const DynamicObject two(pair, "two cubes");
  EXPECT_TRUE(two.closed());
  EXPECT_FALSE(two.convex());
}
