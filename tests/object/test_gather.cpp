#include "object/gather.h"

#include "field/gather.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"
#include "geometry/shapes.h"

#include <gtest/gtest.h>

#include <limits>

using namespace vlf;
using namespace vlf::fields;

namespace {

// The white furnace of side 3 (Le = 1, rho = 0.5): radiance 2, of which the
// walls reflect 1, everywhere.
struct Furnace {
  Scene scene = scenes::furnaceBox(0.5, 1.0, 3.0);
  LightField field = build(scene, parameters(300, 64, 0.5));
};

const Furnace& furnace() {
  static const Furnace f;
  return f;
}

} // namespace

TEST(ObjectGather, GathersTheFieldsRadianceWithoutTheEmission) {
  const Furnace& f = furnace();
  const ObjectGather gather(f.scene, f.field);
  const FieldGather plain(f.scene, f.field);
  const glm::dvec3 x(1.3, 1.6, 1.45);
  for (std::size_t i = 0; i < f.field.directions.size(); ++i) {
    const ObjectGather::Incoming in = gather.incoming(x, i);
    EXPECT_EQ(in.fartherWeight, 0.0);
    EXPECT_NEAR(in.nearer.x, 1.0, 2e-3) << i;
    EXPECT_NEAR(plain.incoming(x, i).x - in.nearer.x, 1.0, 1e-9) << i; // the emission, Le = 1
  }
}

TEST(ObjectGather, APointOnAWallDoesNotReadItsOwnWall) {
  // Neighbouring rays meet the floor's plane upstream of a point on the
  // floor; its back side (dark) must not be taken for the source. Near a
  // wall, at grazing angles, rays passing below the floor come from outside
  // the box: given the floor's normal, the gather leaves them out.
  const Furnace& f = furnace();
  const ObjectGather gather(f.scene, f.field);
  const glm::dvec3 n(0, 1, 0);
  for (const glm::dvec3 x : {glm::dvec3(1.37, 0.0, 1.52), glm::dvec3(0.4, 0.0, 2.61)})
    for (std::size_t i = 0; i < f.field.directions.size(); ++i) {
      if (-glm::dot(f.field.directions.direction(i), n) < 0.05) continue; // the upper hemisphere, off the horizon
      EXPECT_NEAR(gather.incoming(x, i, std::numeric_limits<double>::infinity(), n).nearer.x, 1.0, 2e-3) << i;
    }
}

TEST(ObjectGather, AnObstructionHidesOnlyTheSourcesBeyondIt) {
  const Furnace& f = furnace();
  const ObjectGather gather(f.scene, f.field);
  const glm::dvec3 x(1.5, 1.5, 1.5); // 1.5 from each wall
  const std::size_t down = f.field.directions.nearest({0, 0, 1}); // light arriving from the -z wall...
  const double toWall = 1.5 / std::abs(f.field.directions.direction(down).z);
  const ObjectGather::Incoming before = gather.incoming(x, down, 0.95 * toWall);
  EXPECT_EQ(before.fartherWeight, 1.0);
  EXPECT_NEAR(before.farther.x, 1.0, 2e-3);
  EXPECT_EQ(before.nearer, glm::dvec3(0.0));
  const ObjectGather::Incoming behind = gather.incoming(x, down, 1.05 * toWall);
  EXPECT_EQ(behind.fartherWeight, 0.0);
  EXPECT_NEAR(behind.nearer.x, 1.0, 2e-3);
}

TEST(ObjectGather, AnObjectCoversTheShareOfADirectionItFills) {
  const Furnace& f = furnace();
  const ObjectGather gather(f.scene, f.field);
  const glm::dvec3 x(1.5, 1.5, 0.5);
  const std::size_t i = 17;
  const glm::dvec3 source = -f.field.directions.direction(i);
  // A cube 0.5 away along the source direction fills the cell's disk (of
  // angular radius sqrt(4 pi / 300 / pi) = 0.115, 0.06 across at that
  // distance); one to the side does not touch it; one on the disk's edge
  // covers part of it.
  ObjectTransform t;
  t.scale = 0.3;
  t.translation = x + 0.5 * source;
  const ObjectGather::ObjectCover full = gather.cover(DynamicObject(makeCube(), "cube", t), x, i, 8, 1e-6);
  EXPECT_EQ(full.hitCount, 8);
  EXPECT_EQ(full.coverage(), 1.0);
  EXPECT_NEAR(full.nearest, 0.5 - 0.15, 0.15 * (std::sqrt(3.0) - 1.0)); // the near face, however the cube is turned
  for (int h = 0; h < full.hitCount; ++h) EXPECT_EQ(full.hits[std::size_t(h)].side, Front);
  t.translation = x + glm::dvec3(0.0, 1.0, 0.0);
  EXPECT_EQ(gather.cover(DynamicObject(makeCube(), "cube", t), x, i, 8, 1e-6).hitCount, 0);
  // A sheet across the source direction whose edge runs through the
  // direction's own ray: about half the disk.
  const glm::dvec3 a = std::abs(source.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 side = glm::normalize(glm::cross(a, source)), up = glm::cross(source, side);
  Scene sheet;
  sheet.materials.push_back({"grey", glm::dvec3(0.5), glm::dvec3(0.0)});
  const glm::dvec3 centre = x + source;
  scenes::addQuad(sheet, centre - up, centre + side - up, centre + side + up, centre + up, 0);
  const ObjectGather::ObjectCover half = gather.cover(DynamicObject(sheet, "sheet"), x, i, 16, 1e-6);
  EXPECT_GE(half.coverage(), 0.3);
  EXPECT_LE(half.coverage(), 0.7);
  EXPECT_NEAR(half.nearest, 1.0, 0.01);
}
