#include "geometry/elements.h"
#include "util/error.h"

#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace vlf;

TEST(Elements, CountsAreSquaresOfTheSubdivisionAndAreasAddUp) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  const ElementMesh mesh(box, 0.1);
  std::size_t expected = 0;
  for (std::size_t t = 0; t < box.triangleCount(); ++t) {
    const std::uint32_t m = mesh.subdivision(t);
    EXPECT_GE(m, 7u); // right triangles of legs 1, elements of about 0.1 on a side
    expected += std::size_t(m) * m;
    double area = 0.0;
    for (std::uint32_t e = mesh.firstElement(t); e < mesh.firstElement(t) + m * m; ++e) area += mesh.area(e);
    EXPECT_NEAR(area, box.area(t), 1e-12);
  }
  EXPECT_EQ(mesh.size(), expected);
  EXPECT_EQ(mesh.unsubdividedTriangles(), 0u);
}

TEST(Elements, EveryElementMapsBackFromPointsInsideIt) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  for (double size : {1.5, 0.3, 0.05}) {
    const ElementMesh mesh(box, size);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0.02, 0.98);
    for (std::uint32_t e = 0; e < mesh.size(); ++e) {
      const auto c = mesh.latticeCorners(e);
      // Random interior points, kept away from the edges by the weights' floor.
      for (int k = 0; k < 4; ++k) {
        double a = uniform(rng), b = uniform(rng);
        if (a + b > 1.0) { a = 1.0 - a; b = 1.0 - b; }
        const double wa = 0.02 + 0.94 * a, wb = 0.02 + 0.94 * b * (1.0 - a);
        const glm::dvec2 uv = c[0] + wa * (c[1] - c[0]) + wb * (c[2] - c[0]);
        ASSERT_EQ(mesh.elementAt(mesh.parent(e), uv.x, uv.y), e) << "size " << size;
      }
    }
  }
}

TEST(Elements, LargeElementsLeaveTrianglesWhole) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  const ElementMesh mesh(box, 10.0, ElementUse::Lattice);
  EXPECT_EQ(mesh.size(), box.triangleCount());
  EXPECT_EQ(mesh.unsubdividedTriangles(), box.triangleCount());
  EXPECT_EQ(mesh.clusters(), 0u);
}

// A field's elements join a face's two halves (of one material, coplanar,
// together under an element's area): six elements, a face each.
TEST(Elements, WholeTrianglesOfOneSurfaceShareAnElement) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  const ElementMesh mesh(box, 10.0);
  ASSERT_EQ(mesh.size(), 6u);
  EXPECT_EQ(mesh.clusters(), 6u);
  EXPECT_EQ(mesh.clusteredTriangles(), box.triangleCount());
  std::vector<int> seen(box.triangleCount(), 0);
  for (std::uint32_t e = 0; e < mesh.size(); ++e) {
    ASSERT_TRUE(mesh.clustered(e));
    const auto members = mesh.triangles(e);
    ASSERT_EQ(members.size(), 2u);
    EXPECT_EQ(members[0], mesh.parent(e));
    EXPECT_GT(glm::dot(box.normal(members[0]), box.normal(members[1])), 1.0 - 1e-12);
    EXPECT_NEAR(mesh.area(e), box.area(members[0]) + box.area(members[1]), 1e-12);
    for (const std::uint32_t t : members) {
      ++seen[t];
      EXPECT_EQ(mesh.elementAt(t, 0.2, 0.3), e);
    }
    // The quadrature covers both halves, a quarter each, on the face.
    const auto points = mesh.quadrature(box, e);
    glm::dvec3 mean(0.0);
    for (const QuadraturePoint& q : points) {
      EXPECT_DOUBLE_EQ(q.weight, 0.25);
      EXPECT_NEAR(glm::dot(q.position - box.vertex(members[0], 0), box.normal(members[0])), 0.0, 1e-12);
      EXPECT_EQ(q.normal, box.normal(members[0]));
      mean += q.weight * q.position;
    }
    EXPECT_LT(glm::distance(mean, mesh.centroid(box, e)), 1e-12);
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), std::ptrdiff_t(box.triangleCount()));
}

// A finely tessellated sphere: clusters under an element's area, of facets
// within 3 degrees of the first's normal and within the thickness of its
// plane; the triangles' areas add up; the numbering is the same for any
// scale and position.
TEST(Elements, ClustersOfASphereFollowTheElementSize) {
  const Scene sphere = makeSphere(5); // 20480 facets of a unit sphere
  const double size = 0.25;
  const ElementMesh mesh(sphere, size);
  EXPECT_LT(mesh.size(), sphere.triangleCount() / 5); // 2614: 8 facets a cluster
  EXPECT_GT(mesh.size(), std::size_t(4 * std::numbers::pi / elementArea(size))); // no cluster above an element's area
  double total = 0.0;
  for (std::uint32_t e = 0; e < mesh.size(); ++e) {
    const auto members = mesh.triangles(e);
    double area = 0.0;
    const glm::dvec3 first = sphere.normal(members[0]);
    for (const std::uint32_t t : members) {
      area += sphere.area(t);
      EXPECT_GE(glm::dot(sphere.normal(t), first), std::cos(std::numbers::pi / 60) - 1e-12);
      for (int k = 0; k < 3; ++k)
        EXPECT_LE(std::abs(glm::dot(sphere.vertex(t, k) - sphere.vertex(members[0], 0), first)),
                  mesh.clusterThickness() + 1e-12);
      EXPECT_EQ(mesh.elementAt(t, 1.0 / 3, 1.0 / 3), e);
    }
    EXPECT_NEAR(mesh.area(e), area, 1e-12);
    EXPECT_LE(area, elementArea(size) * (1 + 1e-12));
    total += area;
  }
  double sphereArea = 0.0;
  for (std::size_t t = 0; t < sphere.triangleCount(); ++t) sphereArea += sphere.area(t);
  EXPECT_NEAR(total, sphereArea, 1e-9);
  EXPECT_GT(mesh.clusterThickness(), 0.0);
  EXPECT_LE(mesh.clusterThickness(), size / 64);

  Scene moved = sphere;
  for (glm::dvec3& p : moved.positions) p = 1e3 * p + glm::dvec3(5e3, -2e3, 7e3);
  const ElementMesh scaled(moved, 1e3 * size);
  ASSERT_EQ(scaled.size(), mesh.size());
  for (std::size_t t = 0; t < sphere.triangleCount(); ++t) ASSERT_EQ(scaled.firstElement(t), mesh.firstElement(t));
}

TEST(Elements, SubdivisionFollowsScale) {
  const Scene small = scenes::furnaceBox(0.5, 1.0, 1e-3), large = scenes::furnaceBox(0.5, 1.0, 1e4);
  const ElementMesh a(small, 1e-4), b(large, 1e3);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t t = 0; t < small.triangleCount(); ++t) EXPECT_EQ(a.subdivision(t), b.subdivision(t));
}

TEST(Elements, RejectsNonPositiveSize) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  EXPECT_THROW(ElementMesh(box, 0.0), InputError);
  EXPECT_THROW(ElementMesh(box, -1.0), InputError);
}

namespace {

glm::dvec3 pointAt(const Scene& s, std::size_t t, const glm::dvec2& uv) {
  const glm::dvec3 p0 = s.vertex(t, 0);
  return p0 + uv.x * (s.vertex(t, 1) - p0) + uv.y * (s.vertex(t, 2) - p0);
}

} // namespace

TEST(Elements, CellsUnderAWallAreCutIntoOnePartPerSide) {
  const Scene s = scenes::wallOnFloor(0.3);
  const ElementMesh mesh(s, 0.1);
  ASSERT_GT(mesh.cutCells(), 0u);
  EXPECT_GT(mesh.size(), mesh.latticeCells());
  // Areas still add up per triangle, parts included.
  std::vector<double> area(s.triangleCount(), 0.0);
  for (std::uint32_t e = 0; e < mesh.size(); ++e) area[mesh.parent(e)] += mesh.area(e);
  for (std::size_t t = 0; t < s.triangleCount(); ++t) EXPECT_NEAR(area[t], s.area(t), 1e-12);
  // Random floor points: the element holding each lies on the point's side
  // of the wall, and its outline holds the point.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  int parts = 0;
  for (int k = 0; k < 20000; ++k) {
    const std::size_t t = k % 2;
    double u = uniform(rng), v = uniform(rng);
    if (u + v > 1.0) { u = 1.0 - u; v = 1.0 - v; }
    const glm::dvec3 p = pointAt(s, t, {u, v});
    if (std::abs(p.x - 0.3) < 1e-6) continue;
    const std::uint32_t e = mesh.elementAt(t, u, v);
    ASSERT_EQ(mesh.parent(e), t);
    const glm::dvec3 centroid = mesh.centroid(s, e);
    EXPECT_EQ(p.x > 0.3, centroid.x > 0.3) << "point " << p.x << " in element " << e;
    if (e >= mesh.latticeCells()) ++parts;
  }
  EXPECT_GT(parts, 0);
  // The wall's foot is its boundary: nothing cuts the wall.
  for (std::uint32_t e = mesh.firstElement(2); e < mesh.latticeCells(); ++e) EXPECT_TRUE(mesh.contactsOf(e).empty());
}

TEST(Elements, APartsQuadratureCoversItsOutline) {
  const Scene s = scenes::wallOnFloor(0.3);
  const ElementMesh mesh(s, 0.1);
  int cut = 0;
  for (std::uint32_t e = 0; e < mesh.size(); ++e) {
    const ElementOutline outline = mesh.outline(e);
    if (outline.count == 3) continue;
    ++cut;
    const auto points = mesh.quadrature(s, e);
    double weights = 0.0;
    glm::dvec3 mean(0.0);
    for (const QuadraturePoint& q : points) {
      weights += q.weight;
      mean += q.weight * q.position;
      // Each point on the element's side of the wall.
      EXPECT_EQ(q.position.x > 0.3, mesh.centroid(s, e).x > 0.3);
    }
    EXPECT_NEAR(weights, 1.0, 1e-12);
    // Pieces weighted by area: their centroids average to the element's.
    EXPECT_LT(glm::distance(mean, mesh.centroid(s, e)), 1e-12);
  }
  EXPECT_GT(cut, 0);
}

TEST(Elements, AnObjectsLatticeIgnoresContacts) {
  const ElementMesh mesh(scenes::wallOnFloor(0.3), 0.1, ElementUse::Lattice);
  EXPECT_EQ(mesh.cutCells(), 0u);
  EXPECT_EQ(mesh.size(), mesh.latticeCells());
}
