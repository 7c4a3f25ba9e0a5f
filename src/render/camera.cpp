#include "render/camera.h"

#include "util/error.h"

#include <cmath>
#include <sstream>
#include <string>

namespace vlf {

namespace {

constexpr int maxImageSide = 32768;

struct ViewBasis {
  glm::dvec3 forward, right, up;
  double tanHalfFov, aspect;
};

ViewBasis basisOf(const Camera& camera) {
  ViewBasis basis;
  basis.forward = glm::normalize(camera.at - camera.eye);
  basis.right = glm::normalize(glm::cross(basis.forward, camera.up));
  basis.up = glm::cross(basis.right, basis.forward);
  basis.tanHalfFov = std::tan(glm::radians(camera.fovDegrees) / 2.0);
  basis.aspect = double(camera.width) / double(camera.height);
  return basis;
}

std::string text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string text(const glm::dvec3& v) { return text(v.x) + "," + text(v.y) + "," + text(v.z); }

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

} // namespace

void Camera::validate() const {
  if (!finite(eye)) throw ParameterError("eye", text(eye) + ": the camera position must be finite");
  if (!finite(at)) throw ParameterError("at", text(at) + ": the target must be finite");
  if (!finite(up)) throw ParameterError("up", text(up) + ": the up vector must be finite");
  const glm::dvec3 view = at - eye;
  const double viewLength = glm::length(view);
  if (!(viewLength > 0.0) || !std::isfinite(viewLength))
    throw ParameterError("at", text(at) + ": the target must differ from the camera position (eye " + text(eye) + ")");
  const double upLength = glm::length(up);
  // Relative, so that the test does not depend on the scene's scale.
  if (!(glm::length(glm::cross(view, up)) > 1e-9 * viewLength * upLength))
    throw ParameterError("up", text(up) + ": the up vector must not be zero or parallel to the view direction");
  checkFieldOfView(fovDegrees);
  const auto checkSide = [](int side, const char* parameter) {
    if (side <= 0 || side > maxImageSide)
      throw ParameterError(parameter, std::to_string(side) + ": the image " + parameter + " must be in 1.." +
                                          std::to_string(maxImageSide) + " pixels");
  };
  checkSide(width, "width");
  checkSide(height, "height");
}

glm::dvec3 Camera::rayDirection(double px, double py) const {
  const ViewBasis basis = basisOf(*this);
  const double right = (2.0 * px / width - 1.0) * basis.tanHalfFov * basis.aspect;
  const double up = (1.0 - 2.0 * py / height) * basis.tanHalfFov;
  return glm::normalize(basis.forward + right * basis.right + up * basis.up);
}

std::optional<glm::dvec2> Camera::project(const glm::dvec3& point) const {
  const ViewBasis basis = basisOf(*this);
  const glm::dvec3 offset = point - eye;
  const double depth = glm::dot(offset, basis.forward);
  if (!(depth > 0.0)) return std::nullopt;
  const double right = glm::dot(offset, basis.right) / depth;
  const double up = glm::dot(offset, basis.up) / depth;
  return glm::dvec2((right / (basis.tanHalfFov * basis.aspect) + 1.0) * width / 2.0,
                    (1.0 - up / basis.tanHalfFov) * height / 2.0);
}

void checkFieldOfView(double degrees) {
  if (!(degrees > 0.0 && degrees < 180.0))
    throw ParameterError("fovDegrees", text(degrees) + ": the field of view must be in (0, 180) degrees");
}

Camera cornellBoxCamera(int width, int height) {
  Camera camera;
  camera.eye = {278.0, 273.0, -800.0};
  camera.at = {278.0, 273.0, 0.0};
  camera.up = {0.0, 1.0, 0.0};
  camera.fovDegrees = 39.3077;
  camera.width = width;
  camera.height = height;
  return camera;
}

} // namespace vlf
