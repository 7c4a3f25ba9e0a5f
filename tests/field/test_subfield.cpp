#include "field/subfield.h"

#include "field/directions.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

using namespace vlf;

TEST(Subfield, FrameIsOrthonormalAndRightHanded) {
  const DirectionSet directions(4);
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const SubfieldGrid g(directions.direction(i), glm::dvec3(1, 2, 3), 2.0, 16);
    EXPECT_NEAR(glm::length(g.u), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(g.v), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(g.u, g.v), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(g.u, g.w), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::cross(g.u, g.v) - g.w), 0.0, 1e-12);
    const glm::dvec2 cell = g.cellPosition(g.rayOrigin(3, 11));
    EXPECT_NEAR(cell.x, 3.5, 1e-9);
    EXPECT_NEAR(cell.y, 11.5, 1e-9);
  }
}

// Every ray through a closed box enters and leaves it once: a ray that slipped
// through a shared edge or a quad's diagonal would cross only once, or never.
TEST(Subfield, RaysThroughAClosedBoxCrossItExactlyTwice) {
  const Scene box = scenes::furnaceBox(0.5, 1.0);
  const EmbreeScene embree(box);
  const ElementMesh mesh(box, 0.2);
  const DirectionSet directions(6);
  const Bounds bounds = box.bounds();
  for (std::size_t p = 0; p < directions.pairCount(); ++p) {
    const SubfieldGrid grid(directions.direction(directions.pairDirection(p)), bounds.centre(), bounds.radius(), 96);
    const Subfield field = traceSubfield(embree, box, mesh, grid);
    EXPECT_EQ(field.tracedRays + field.skippedCells, grid.cellCount());
    std::uint64_t hitRays = 0;
    for (std::size_t c = 0; c < grid.cellCount(); ++c) {
      const std::uint32_t n = field.rayStart[c + 1] - field.rayStart[c];
      ASSERT_TRUE(n == 0 || n == 2) << "pair " << p << " cell " << c << ": " << n << " crossings";
      if (n == 2) {
        ++hitRays;
        // Fronts look into the box: the ray enters through a face whose front
        // looks along +w and leaves through one whose front looks against it.
        const std::uint32_t first = field.crossings[field.rayStart[c]], second = field.crossings[field.rayStart[c] + 1];
        EXPECT_GT(glm::dot(box.normal(mesh.parent(first)), grid.w), -1e-12);
        EXPECT_LT(glm::dot(box.normal(mesh.parent(second)), grid.w), 1e-12);
      }
    }
    // The box's projected area along w, over the cell area.
    const glm::dvec3 w = glm::abs(grid.w);
    const double expected = (w.x + w.y + w.z) / grid.cellArea();
    EXPECT_NEAR(double(hitRays), expected, 0.03 * expected + 4 * 96) << "pair " << p;
  }
}

TEST(Subfield, EmptyCellsAreSkipped) {
  // A flat square seen nearly edge-on covers a thin band of the window.
  const Scene flat = scenes::squareEmitterOverFloor(0.5, 0.01, 1.0, 1.0);
  const EmbreeScene embree(flat);
  const ElementMesh mesh(flat, 0.25);
  const Bounds bounds = flat.bounds();
  const SubfieldGrid grid(glm::normalize(glm::dvec3(1.0, 0.05, 0.3)), bounds.centre(), bounds.radius(), 64);
  const Subfield field = traceSubfield(embree, flat, mesh, grid);
  EXPECT_GT(field.skippedCells, grid.cellCount() / 2);
  EXPECT_GT(field.crossings.size(), 0u);
  EXPECT_EQ(field.tracedRays + field.skippedCells, grid.cellCount());
}
