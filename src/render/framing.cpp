#include "render/framing.h"

#include "geometry/embree_scene.h"

#include <algorithm>
#include <cmath>

namespace vlf {

namespace {
constexpr double widestFovDegrees = 120.0;
}

Camera frameScene(const Scene& scene, const glm::dvec3& at, std::optional<double> fovDegrees, int width, int height) {
  const Bounds bounds = scene.bounds();
  const glm::dvec3 extent = bounds.upper - bounds.lower;
  // The view axis and the horizontal axis across it.
  const int axis = extent.z >= extent.x ? 2 : 0, across = axis == 2 ? 0 : 2;
  glm::dvec3 forward(0.0);
  forward[axis] = 1.0;
  const double aspect = double(width) / double(height);
  // Half the vertical size that a view must hold for the bounds' cross-section to fit it.
  const double halfSection = 0.5 * std::max(extent.y, extent[across] / aspect);

  Camera camera;
  camera.at = at;
  camera.up = {0.0, 1.0, 0.0};
  camera.width = width;
  camera.height = height;
  camera.fovDegrees = fovDegrees.value_or(defaultFovDegrees);
  const double tanHalfFov = std::tan(glm::radians(camera.fovDegrees) / 2.0);
  // Outside: the near face fills the view.
  const double outside = at[axis] - bounds.lower[axis] + halfSection / tanHalfFov;
  camera.eye = at - outside * forward;

  const EmbreeScene embree(scene);
  const double offset = rayOffset * std::max(bounds.radius(), 1e-300);
  if (const auto hit = embree.intersect(at, -forward, offset, outside)) {
    const double inside = 0.99 * hit->t;
    camera.eye = at - inside * forward;
    if (!fovDegrees)
      camera.fovDegrees = std::min(widestFovDegrees, 2.0 * glm::degrees(std::atan(halfSection / inside)));
  }
  return camera;
}

} // namespace vlf
