#include "render/camera.h"
#include "util/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace {

vlf::Camera offAxisCamera() {
  vlf::Camera camera;
  camera.eye = {1.0, 2.0, 5.0};
  camera.at = {-0.5, 0.7, -1.0};
  camera.up = {0.1, 1.0, 0.2}; // not orthogonal to the view: trueUp fixes it
  camera.fovDegrees = 55.0;
  camera.width = 320;
  camera.height = 200;
  return camera;
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

TEST(Camera, CentreRayIsTheViewDirection) {
  const vlf::Camera camera = offAxisCamera();
  expectNear(camera.rayDirection(camera.width / 2.0, camera.height / 2.0), glm::normalize(camera.at - camera.eye),
             1e-12);
}

TEST(Camera, TopLeftPixelLooksUpAndLeft) {
  vlf::Camera camera; // at the origin, looking down -z, y up
  camera.width = 200;
  camera.height = 100;
  camera.fovDegrees = 90.0;
  const glm::dvec3 topLeft = camera.rayDirection(0.0, 0.0);
  EXPECT_LT(topLeft.x, 0.0);
  EXPECT_GT(topLeft.y, 0.0);
  EXPECT_LT(topLeft.z, 0.0);
  // The corner of the image: tan(45°) vertically, times the aspect ratio horizontally.
  expectNear(topLeft, glm::normalize(glm::dvec3(-2.0, 1.0, -1.0)), 1e-12);
  expectNear(camera.rayDirection(0.5, 0.5), glm::normalize(glm::dvec3(-2.0 * 0.995, 0.99, -1.0)), 1e-12);
}

TEST(Camera, RaysAreUnitLength) {
  const vlf::Camera camera = offAxisCamera();
  EXPECT_NEAR(glm::length(camera.rayDirection(3.0, 190.0)), 1.0, 1e-12);
}

TEST(Camera, ProjectInvertsRayDirection) {
  const vlf::Camera camera = offAxisCamera();
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> x(0.0, camera.width), y(0.0, camera.height), distance(0.1, 50.0);
  for (int i = 0; i < 1000; ++i) {
    const double px = x(random), py = y(random);
    const auto pixel = camera.project(camera.eye + distance(random) * camera.rayDirection(px, py));
    ASSERT_TRUE(pixel.has_value());
    EXPECT_NEAR(pixel->x, px, 1e-9);
    EXPECT_NEAR(pixel->y, py, 1e-9);
  }
}

TEST(Camera, PointsAboveTheTargetProjectIntoTheTopHalf) {
  const vlf::Camera camera = offAxisCamera();
  const auto above = camera.project(camera.at + glm::dvec3(0.0, 0.5, 0.0));
  ASSERT_TRUE(above.has_value());
  EXPECT_LT(above->y, camera.height / 2.0);
  const auto target = camera.project(camera.at);
  ASSERT_TRUE(target.has_value());
  EXPECT_NEAR(target->x, camera.width / 2.0, 1e-9);
  EXPECT_NEAR(target->y, camera.height / 2.0, 1e-9);
}

TEST(Camera, PointsBehindTheEyeDoNotProject) {
  const vlf::Camera camera = offAxisCamera();
  EXPECT_FALSE(camera.project(camera.eye - (camera.at - camera.eye)).has_value());
  EXPECT_FALSE(camera.project(camera.eye).has_value());
}

void expectInvalid(const vlf::Camera& camera, const std::string& parameter, const std::string& problem) {
  try {
    camera.validate();
    ADD_FAILURE() << "no ParameterError for " << parameter;
  } catch (const vlf::ParameterError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.parameter(), parameter) << message;
    EXPECT_EQ(message.rfind(parameter + " ", 0), 0u) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
}

TEST(Camera, ValidateAcceptsAReasonableCamera) {
  EXPECT_NO_THROW(offAxisCamera().validate());
  EXPECT_NO_THROW(vlf::Camera().validate());
}

TEST(Camera, ValidateNamesTheBadMember) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  vlf::Camera camera = offAxisCamera();

  camera.at = camera.eye;
  expectInvalid(camera, "at", "must differ from the camera position");

  camera = offAxisCamera();
  camera.up = 3.0 * (camera.at - camera.eye);
  expectInvalid(camera, "up", "parallel to the view direction");
  camera.up = glm::dvec3(0.0);
  expectInvalid(camera, "up", "zero");

  camera = offAxisCamera();
  camera.eye.y = nan;
  expectInvalid(camera, "eye", "finite");
  camera = offAxisCamera();
  camera.at.z = inf;
  expectInvalid(camera, "at", "finite");
  camera = offAxisCamera();
  camera.up.x = nan;
  expectInvalid(camera, "up", "finite");

  for (double fov : {0.0, -10.0, 180.0, 190.0, nan}) {
    camera = offAxisCamera();
    camera.fovDegrees = fov;
    expectInvalid(camera, "fovDegrees", "the field of view must be in (0, 180) degrees");
  }
  camera.fovDegrees = 190.0;
  try {
    camera.validate();
  } catch (const vlf::InputError& error) {
    EXPECT_STREQ(error.what(), "fovDegrees 190: the field of view must be in (0, 180) degrees");
  }

  for (int size : {0, -4, 32769}) {
    camera = offAxisCamera();
    camera.width = size;
    expectInvalid(camera, "width", "1..32768");
    camera = offAxisCamera();
    camera.height = size;
    expectInvalid(camera, "height", "1..32768");
  }
  camera = offAxisCamera();
  camera.width = camera.height = 32768;
  EXPECT_NO_THROW(camera.validate());
}

} // namespace
