#include "geometry/contacts.h"

#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace vlf;

namespace {

std::vector<Contact> on(const std::vector<Contact>& contacts, std::uint32_t triangle) {
  std::vector<Contact> result;
  std::copy_if(contacts.begin(), contacts.end(), std::back_inserter(result),
               [&](const Contact& c) { return c.triangle == triangle; });
  return result;
}

// The segment's ends, whichever way round, against two points.
void expectSegment(const Contact& c, const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  const bool forward = glm::distance(c.from, a) < glm::distance(c.from, b);
  EXPECT_LT(glm::distance(c.from, forward ? a : b), tolerance);
  EXPECT_LT(glm::distance(c.to, forward ? b : a), tolerance);
}

} // namespace

TEST(Contacts, AWallOnAFloorCutsTheFloorAlongItsFoot) {
  const Scene s = scenes::wallOnFloor(0.5);
  const std::vector<Contact> contacts = findContacts(s, 0.01);
  // The floor's two triangles meet along the diagonal (-1,-1)-(1,1), which
  // the foot crosses at (0.5, 0.5): each holds one part of the foot.
  const auto first = on(contacts, 0), second = on(contacts, 1);
  ASSERT_EQ(first.size(), 1u);
  ASSERT_EQ(second.size(), 1u);
  expectSegment(first[0], {0.5, 0, 0.5}, {0.5, 0, 1}, 1e-6);
  expectSegment(second[0], {0.5, 0, -1}, {0.5, 0, 0.5}, 1e-6);
  // The wall's foot is its own boundary edge: nothing lies beyond it on the wall.
  EXPECT_TRUE(on(contacts, 2).empty());
  EXPECT_TRUE(on(contacts, 3).empty());
  // The barycentric ends match the points.
  for (const Contact& c : contacts) {
    const glm::dvec3 p0 = s.vertex(c.triangle, 0), e1 = s.vertex(c.triangle, 1) - p0, e2 = s.vertex(c.triangle, 2) - p0;
    EXPECT_LT(glm::distance(p0 + c.fromUV.x * e1 + c.fromUV.y * e2, c.from), 1e-9);
    EXPECT_LT(glm::distance(p0 + c.toUV.x * e1 + c.toUV.y * e2, c.to), 1e-9);
  }
}

TEST(Contacts, AClosedBoxHasNone) {
  // Every face meets the others only along its own boundary.
  EXPECT_TRUE(findContacts(scenes::furnaceBox(0.5, 1.0), 0.05).empty());
}

TEST(Contacts, APanelJustBelowACeilingCutsItAlongItsOutlineWithinTheTolerance) {
  Scene s;
  s.materials = {{"ceiling", glm::dvec3(0.5), glm::dvec3(0.0)}, {"lamp", glm::dvec3(0.5), glm::dvec3(10.0)}};
  scenes::addQuad(s, {-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}, 0); // facing down
  const double gap = 0.001;
  scenes::addQuad(s, {-0.2, 1 - gap, -0.2}, {0.2, 1 - gap, -0.2}, {0.2, 1 - gap, 0.2}, {-0.2, 1 - gap, 0.2}, 1);
  const std::vector<Contact> near = findContacts(s, 2 * gap);
  // The square's four edges, in pieces where the ceiling's diagonal crosses
  // them: their lengths add up to the perimeter.
  double length = 0.0;
  for (const Contact& c : near) {
    EXPECT_LT(c.triangle, 2u); // on the ceiling, not on the lamp
    EXPECT_NEAR(c.from.y, 1.0, 1e-12);
    EXPECT_NEAR(c.to.y, 1.0, 1e-12);
    length += glm::distance(c.from, c.to);
  }
  EXPECT_NEAR(length, 4 * 0.4, 1e-9);
  EXPECT_TRUE(findContacts(s, 0.5 * gap).empty());
}

TEST(Contacts, ATriangleThroughAFloorCutsItWhereItPasses) {
  Scene s;
  s.materials = {{"floor", glm::dvec3(0.5), glm::dvec3(0.0)}, {"fin", glm::dvec3(0.5), glm::dvec3(0.0)}};
  scenes::addQuad(s, {-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1}, 0);
  // A vertical triangle in z = -0.5 from y = -0.5 to y = 0.5, apex up.
  s.positions.insert(s.positions.end(), {{-0.5, -0.5, -0.5}, {0.5, -0.5, -0.5}, {0.0, 0.5, -0.5}});
  s.triangles.push_back({4, 5, 6});
  s.triangleMaterial.push_back(1);
  const std::vector<Contact> contacts = findContacts(s, 0.01);
  const auto floor = on(contacts, 1); // the half z < x holds the whole crossing
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_TRUE(on(contacts, 0).empty());
  // The fin's width halfway up: from x = -0.25 to 0.25 (the ends may reach
  // past the fin by the clip's edge tolerance, 1e-7 of the triangle).
  expectSegment(floor[0], {-0.25, 0, -0.5}, {0.25, 0, -0.5}, 1e-6);
  // The floor passes through the fin too, cutting it at y = 0.
  const auto fin = on(contacts, 2);
  ASSERT_EQ(fin.size(), 1u);
  expectSegment(fin[0], {-0.25, 0, -0.5}, {0.25, 0, -0.5}, 1e-6);
}

TEST(Contacts, FollowScaleAndPosition) {
  const Scene base = scenes::wallOnFloor(0.5);
  const std::vector<Contact> reference = findContacts(base, 0.01);
  for (const double scale : {1e-3, 1e4}) {
    glm::dmat4 m(scale);
    m[3] = glm::dvec4(3e3 * scale, -2e3 * scale, 1e3 * scale, 1.0);
    Scene moved;
    moved.append(base, m);
    const std::vector<Contact> contacts = findContacts(moved, 0.01 * scale);
    ASSERT_EQ(contacts.size(), reference.size()) << scale;
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      EXPECT_EQ(contacts[i].triangle, reference[i].triangle);
      EXPECT_NEAR(contacts[i].fromUV.x, reference[i].fromUV.x, 1e-9);
      EXPECT_NEAR(contacts[i].fromUV.y, reference[i].fromUV.y, 1e-9);
      EXPECT_NEAR(contacts[i].toUV.x, reference[i].toUV.x, 1e-9);
      EXPECT_NEAR(contacts[i].toUV.y, reference[i].toUV.y, 1e-9);
    }
  }
}
