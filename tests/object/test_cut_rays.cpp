#include "object/cut_rays.h"

#include "geometry/obj_loader.h"
#include "geometry/shapes.h"
#include "fields_for_tests.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

using namespace vlf;
using namespace vlf::fields;

namespace {

FieldParameters smallField(const Scene& scene) {
  FieldParameters p = FieldParameters::preset(Quality::Draft, scene);
  p.directions = 192;
  p.resolution = 48;
  return p;
}

struct CornellCase {
  Scene scene = loadObj(std::string(VLF_DATA_DIR) + "/scenes/cornell-box.obj", false, nullptr);
  LightField field = build(scene, smallField(scene));
};

CornellCase& cornell() {
  static CornellCase c;
  return c;
}

// Every side's couplings plus escapes equal its crossings after the cut (the
// change is symmetric by its form, a link changing both G_ab and G_ba): the
// ledger's identity with the object in place. The inner sides of a closed
// object are dark (field_update makes them absorb all), so the links between
// two of them are left out: those rows fall short of their crossings.
void expectConsistent(const LightField& field, const CutTransport& cut, const DynamicObject& object) {
  const std::size_t cells = object.cells().size();
  const TransportMatrix& G = *field.transport;
  ASSERT_EQ(cut.objectSides, 2 * cells);
  ASSERT_EQ(cut.links.size(), field.subfields->size());
  std::vector<long long> rows(cut.sides(), 0);
  for (const auto& pair : cut.links)
    for (const CutTransport::Link& link : pair) {
      ASSERT_LT(link.b, cut.sides());
      rows[link.a] += link.count;
      if (link.a != link.b) rows[link.b] += link.count;
    }
  for (std::uint32_t x = 0; x < cut.sides(); ++x) {
    long long row = rows[x];
    if (x < G.sides())
      for (std::uint64_t k = G.rowStart[x]; k < G.rowStart[x + 1]; ++k) row += G.count[k];
    const long long escapes = (x < G.sides() ? G.escapes[x] : 0) + cut.escapeChange[x];
    const long long crossings = x < G.sides() ? G.crossings[x / 2] : cut.objectCrossings[(x - G.sides()) / 2];
    ASSERT_GE(escapes, 0) << "side " << x;
    if (x >= G.sides() && object.closed() && (x - G.sides()) % 2 == Back)
      ASSERT_LE(row + escapes, crossings) << "side " << x;
    else
      ASSERT_EQ(row + escapes, crossings) << "side " << x;
  }
}

} // namespace

TEST(CutRays, SphereInTheCornellBoxKeepsEveryRowBalanced) {
  CornellCase& c = cornell();
  const DynamicObject sphere(*builtinShape("sphere"), "sphere", at({370, 80, 110}, 80));
  const CutTransport cut = cutTransport(c.scene, c.field, sphere);
  EXPECT_GT(cut.cutRays, 1000u);
  // A closed object is crossed an even number of times by every ray: twice
  // by each ray through a sphere.
  EXPECT_EQ(cut.objectHits, 2 * cut.cutRays);
  expectConsistent(c.field, cut, sphere);
  // Nothing static inside it: no link reaches its dark inner sides.
  for (const auto& pair : cut.links)
    for (const CutTransport::Link& link : pair)
      for (std::uint32_t x : {link.a, link.b}) ASSERT_FALSE(x >= cut.staticSides && (x - cut.staticSides) % 2 == Back);
}

TEST(CutRays, CubeRestingOnTheFloorAndHalfInAWallStayConsistent) {
  CornellCase& c = cornell();
  // Resting on the floor (y = 0) and poking through the right wall (x = 0).
  for (const glm::dvec3& position : {glm::dvec3(200, 50, 200), glm::dvec3(10, 100, 300)}) {
    const DynamicObject cube(*builtinShape("cube"), "cube", at(position, 100));
    const CutTransport cut = cutTransport(c.scene, c.field, cube);
    EXPECT_EQ(cut.objectHits % 2, 0u);
    expectConsistent(c.field, cut, cube);
  }
}

TEST(CutRays, AnOpenBoxKeepsTheLinksInsideIt) {
  // A cube without its top is open: light gets in, so its inner sides take
  // part, and every ray through both walls links them.
  CornellCase& c = cornell();
  Scene box = makeCube();
  Scene open = box;
  open.triangles.clear();
  open.triangleMaterial.clear();
  for (std::size_t t = 0; t < box.triangleCount(); ++t)
    if (box.normal(t).y < 0.5) {
      open.triangles.push_back(box.triangles[t]);
      open.triangleMaterial.push_back(box.triangleMaterial[t]);
    }
  const DynamicObject object(open, "open box", at({278, 200, 280}, 100));
  ASSERT_FALSE(object.closed());
  const CutTransport cut = cutTransport(c.scene, c.field, object);
  std::size_t inner = 0;
  for (const auto& pair : cut.links)
    for (const CutTransport::Link& link : pair)
      inner += link.a >= cut.staticSides && (link.a - cut.staticSides) % 2 == Back &&
               (link.b - cut.staticSides) % 2 == Back;
  EXPECT_GT(inner, 1000u);
  expectConsistent(c.field, cut, object);
}

TEST(CutRays, ObjectCrossingsFollowItsProjectedArea) {
  // Over the whole sphere of directions, the rays crossing a convex body are
  // its mean projected area (a quarter of its surface) over the cell area,
  // per direction pair.
  CornellCase& c = cornell();
  const DynamicObject sphere(*builtinShape("sphere"), "sphere", at({211.3, 147.9, 333.7}, 60)); // off the centre, so the grids do not all sample it alike
  const CutTransport cut = cutTransport(c.scene, c.field, sphere);
  double area = 0.0;
  for (std::size_t t = 0; t < sphere.mesh().triangleCount(); ++t) area += sphere.mesh().area(t);
  const SubfieldGrid& grid = (*c.field.subfields)[0].grid;
  const double expected = double(c.field.subfields->size()) * area / 4.0 / grid.cellArea();
  EXPECT_NEAR(double(cut.cutRays) / expected, 1.0, 0.03);
}

TEST(CutRays, NothingChangesForAnObjectOutsideEveryRay) {
  CornellCase& c = cornell();
  const DynamicObject far(*builtinShape("cube"), "cube", at({1e6, 1e6, 1e6}, 10));
  const CutTransport cut = cutTransport(c.scene, c.field, far);
  EXPECT_EQ(cut.cutRays, 0u);
  for (const auto& pair : cut.links) EXPECT_TRUE(pair.empty());
  for (std::int32_t e : cut.escapeChange) EXPECT_EQ(e, 0);
}

TEST(CutRays, IndependentOfThreadCount) {
  CornellCase& c = cornell();
  const DynamicObject sphere(*builtinShape("sphere"), "sphere", at({370, 80, 110}, 80));
  CutTransport one, many;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = cutTransport(c.scene, c.field, sphere);
  }
  many = cutTransport(c.scene, c.field, sphere);
  ASSERT_EQ(one.links.size(), many.links.size());
  for (std::size_t p = 0; p < one.links.size(); ++p) {
    ASSERT_EQ(one.links[p].size(), many.links[p].size());
    for (std::size_t k = 0; k < one.links[p].size(); ++k) {
      EXPECT_EQ(one.links[p][k].a, many.links[p][k].a);
      EXPECT_EQ(one.links[p][k].b, many.links[p][k].b);
      EXPECT_EQ(one.links[p][k].count, many.links[p][k].count);
    }
  }
  EXPECT_EQ(one.escapeChange, many.escapeChange);
  EXPECT_EQ(one.objectCrossings, many.objectCrossings);
}
