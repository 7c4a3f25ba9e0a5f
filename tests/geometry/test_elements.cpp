#include "geometry/elements.h"
#include "util/error.h"

#include "scenes_for_tests.h"

#include <gtest/gtest.h>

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
  const ElementMesh mesh(box, 10.0);
  EXPECT_EQ(mesh.size(), box.triangleCount());
  EXPECT_EQ(mesh.unsubdividedTriangles(), box.triangleCount());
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
