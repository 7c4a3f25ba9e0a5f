#pragma once
// Pinhole camera, the contract of `vlf render`: fovDegrees is the full vertical
// field of view; pixel (0, 0) is the top-left; x grows right, y grows down.
#include <glm/glm.hpp>

#include <optional>

namespace vlf {

struct Camera {
  glm::dvec3 eye{0.0}, at{0.0, 0.0, -1.0}, up{0.0, 1.0, 0.0};
  double fovDegrees = 40.0;
  int width = 256, height = 256;

  // ParameterError naming the member (eye, at, up, fovDegrees, width, height)
  // when a value is not finite, eye == at, up is zero or parallel to the
  // view, the fov is outside (0, 180), or a side is outside 1..32768.
  void validate() const;
  // Unit direction of the ray through image position (px, py), in pixels:
  // (0.5, 0.5) is the centre of the top-left pixel.
  glm::dvec3 rayDirection(double px, double py) const;
  // Image position of a world point; nothing when it is behind the eye.
  std::optional<glm::dvec2> project(const glm::dvec3& point) const;
};

// ParameterError naming fovDegrees unless `degrees` is in (0, 180).
void checkFieldOfView(double degrees);

// The camera of the original Cornell box data (data/scenes/cornell-box.obj's
// header): the canonical view of the default scene.
Camera cornellBoxCamera(int width, int height);

} // namespace vlf
