// The default camera: from outside an open scene its near face fills the
// view; inside a closed room the eye is just inside the wall and the room's
// cross-section fills the view.
#include "render/framing.h"

#include "geometry/obj_loader.h"
#include "scenes_for_tests.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace {

using vlf::Camera;
using vlf::Scene;

// Embree hits are found in float, relative to the scene's bounding radius:
// positions from them are good to about 1e-7 of it.
double hitTolerance(const Scene& scene) { return 1e-6 * scene.bounds().radius(); }

// The smallest distance, in pixels, from the projection of `points` to the
// image border: 0 when one touches it; negative when one falls outside.
double margin(const Camera& camera, std::initializer_list<glm::dvec3> points) {
  double smallest = INFINITY;
  for (const glm::dvec3& p : points) {
    const auto pixel = camera.project(p);
    if (!pixel) return -INFINITY;
    smallest = std::min({smallest, pixel->x, pixel->y, camera.width - pixel->x, camera.height - pixel->y});
  }
  return smallest;
}


TEST(Framing, CornellBoxFromOutsideComesCloseToItsOwnCamera) {
  const Scene box = vlf::loadObj(std::filesystem::path(VLF_DATA_DIR) / "scenes" / "cornell-box.obj", true);
  const Camera camera = vlf::frameScene(box, box.bounds().centre(), std::nullopt, 512, 512);
  camera.validate();
  EXPECT_EQ(camera.fovDegrees, vlf::defaultFovDegrees);
  // Looking along +z, as the original data's camera does (eye 278, 273, -800; fov 39.3).
  EXPECT_NEAR(camera.eye.x, 278.0, 0.5);
  EXPECT_NEAR(camera.eye.y, 273.0, 2.0);
  EXPECT_NEAR(camera.eye.z, -800.0, 50.0);
  EXPECT_EQ(camera.at.x, camera.eye.x);
  EXPECT_EQ(camera.at.y, camera.eye.y);
  // The open front (z = 0, 556 x 548.8) fills the view: inside it, touching a border.
  const double m = margin(camera, {{0, 0, 0}, {556, 0, 0}, {0, 548.8, 0}, {556, 548.8, 0}});
  EXPECT_GE(m, 0.0);
  EXPECT_LT(m, 1.0);
}

TEST(Framing, ClosedRoomFromJustInsideTheNearWall) {
  const Scene room = vlf::scenes::furnaceBox(0.5, 1.0, 4.0); // closed, [0, 4]^3
  const glm::dvec3 centre(2.0);
  const Camera camera = vlf::frameScene(room, centre, std::nullopt, 300, 200);
  camera.validate();
  EXPECT_NEAR(camera.eye.z, 0.02, hitTolerance(room)); // 1% of the way from the wall to the centre
  EXPECT_EQ(camera.eye.x, 2.0);
  EXPECT_EQ(camera.eye.y, 2.0);
  // The cross-section through the centre fills the view: the width, at aspect 3:2, holds its height.
  const double m = margin(camera, {{0, 0, 2}, {4, 0, 2}, {0, 4, 2}, {4, 4, 2}});
  EXPECT_GE(m, -0.01);
  EXPECT_LT(m, 1.0);
  EXPECT_GT(camera.fovDegrees, vlf::defaultFovDegrees);
}

TEST(Framing, AGivenFieldOfViewIsKeptInside) {
  const Scene room = vlf::scenes::furnaceBox(0.5, 1.0, 4.0);
  const Camera camera = vlf::frameScene(room, glm::dvec3(2.0), 30.0, 64, 64);
  EXPECT_EQ(camera.fovDegrees, 30.0);
  EXPECT_NEAR(camera.eye.z, 0.02, hitTolerance(room));
}

TEST(Framing, ThickWallEyeStaysOnItsInnerSide) {
  // The room's near wall has an outer face 0.5 further out: the eye is inside the inner one.
  Scene room = vlf::scenes::furnaceBox(0.5, 1.0, 4.0);
  vlf::scenes::addQuad(room, {0, 0, -0.5}, {0, 4, -0.5}, {4, 4, -0.5}, {4, 0, -0.5}, 0); // faces -z
  const Camera camera = vlf::frameScene(room, {2.0, 2.0, 1.75}, std::nullopt, 64, 64);
  EXPECT_NEAR(camera.eye.z, 0.0175, hitTolerance(room));
}

TEST(Framing, SomethingBetweenTheCentreAndTheWall) {
  // A panel at z = 1 hides the near wall from the centre: the eye is just in front of the panel.
  Scene room = vlf::scenes::furnaceBox(0.5, 1.0, 4.0);
  vlf::scenes::addQuad(room, {1.5, 1.5, 1.0}, {2.5, 1.5, 1.0}, {2.5, 2.5, 1.0}, {1.5, 2.5, 1.0}, 0);
  const Camera camera = vlf::frameScene(room, glm::dvec3(2.0), std::nullopt, 64, 64);
  EXPECT_NEAR(camera.eye.z, 1.01, hitTolerance(room));
}

TEST(Framing, LongerAlongXLooksAlongX) {
  // Two rooms side by side along x: the view runs along them, from inside the x = 0 wall.
  Scene rooms = vlf::scenes::furnaceBox(0.5, 1.0, 1.0);
  for (glm::dvec3& p : rooms.positions) p.x *= 2.0;
  const Camera camera = vlf::frameScene(rooms, {1.0, 0.5, 0.5}, std::nullopt, 64, 64);
  EXPECT_NEAR(camera.eye.x, 0.01, hitTolerance(rooms));
  EXPECT_EQ(camera.eye.y, 0.5);
  EXPECT_EQ(camera.eye.z, 0.5);
}

} // namespace
