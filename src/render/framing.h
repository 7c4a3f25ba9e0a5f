#pragma once
// The default camera of `vlf render` and `vlf view`, from the scene's bounds
// (y up): it looks along the longer of the bounds' x and z sides, towards +x
// or +z, at a point `at` (the bounds' centre unless given). From outside, the
// eye is on the line through `at` in front of the bounds, far enough for their
// near face to fill the view. If a surface hides `at` from there (the wall of
// a closed room), the eye comes along that line to just inside the first
// surface seen from `at` (1% of the way back towards `at`) and, unless the
// field of view is given, the view widens until the bounds' cross-section
// through `at` fills it (at most 120 degrees).
#include "geometry/scene.h"
#include "render/camera.h"

#include <optional>

namespace vlf {

// Vertical field of view when none is given and the eye is outside the scene.
constexpr double defaultFovDegrees = 40.0;

// eye, at, up (0, 1, 0) and fovDegrees framed as above; width and height as given.
Camera frameScene(const Scene& scene, const glm::dvec3& at, std::optional<double> fovDegrees, int width, int height);

} // namespace vlf
