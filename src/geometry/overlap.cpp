#include "geometry/overlap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace vlf {

namespace {

// Whether `axis` separates the triangle (corners relative to the box's
// centre) from the open box of half sizes `half`: their projections meet
// at most at an end. A zero axis (parallel edges) separates nothing.
bool separates(const glm::dvec3& axis, const std::array<glm::dvec3, 3>& corner, const glm::dvec3& half) {
  if (glm::dot(axis, axis) == 0.0) return false;
  const double p0 = glm::dot(axis, corner[0]), p1 = glm::dot(axis, corner[1]), p2 = glm::dot(axis, corner[2]);
  const double reach = half.x * std::abs(axis.x) + half.y * std::abs(axis.y) + half.z * std::abs(axis.z);
  return std::min({p0, p1, p2}) >= reach || std::max({p0, p1, p2}) <= -reach;
}

bool entersAny(const Scene& scene, const Bounds& box, const std::vector<std::size_t>& triangles) {
  return std::any_of(triangles.begin(), triangles.end(), [&](std::size_t t) {
    return boxOverlapsTriangle(box, scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2));
  });
}

// How far inside a surface a box must reach to enter it.
double marginOf(const Scene& scene) {
  const Bounds all = scene.bounds();
  return 1e-6 * glm::length(all.upper - all.lower);
}

Bounds shrunk(const Bounds& box, double margin) {
  return {box.lower + margin, box.upper - margin};
}

} // namespace

bool boxOverlapsTriangle(const Bounds& box, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 centre = box.centre(), half = 0.5 * (box.upper - box.lower);
  if (half.x < 0.0 || half.y < 0.0 || half.z < 0.0) return false;
  const std::array<glm::dvec3, 3> corner{a - centre, b - centre, c - centre};
  const std::array<glm::dvec3, 3> edge{corner[1] - corner[0], corner[2] - corner[1], corner[0] - corner[2]};
  const std::array<glm::dvec3, 3> boxAxis{glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)};
  for (const glm::dvec3& axis : boxAxis)
    if (separates(axis, corner, half)) return false;
  if (separates(glm::cross(edge[0], edge[1]), corner, half)) return false;
  for (const glm::dvec3& e : edge)
    for (const glm::dvec3& axis : boxAxis)
      if (separates(glm::cross(e, axis), corner, half)) return false;
  return true;
}

std::vector<std::size_t> trianglesEntered(const Scene& scene, const Bounds& box) {
  const Bounds inner = shrunk(box, marginOf(scene));
  std::vector<std::size_t> entered;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t)
    if (boxOverlapsTriangle(inner, scene.vertex(t, 0), scene.vertex(t, 1), scene.vertex(t, 2))) entered.push_back(t);
  return entered;
}

Bounds sweep(const Bounds& box, const glm::dvec3& move) {
  return {glm::min(box.lower, box.lower + move), glm::max(box.upper, box.upper + move)};
}

double freeFraction(const Scene& scene, const std::function<Bounds(double)>& boxAt,
                    const std::vector<std::size_t>& allowed) {
  std::vector<std::size_t> blocking = trianglesEntered(scene, boxAt(1.0));
  std::erase_if(blocking, [&](std::size_t t) { return std::find(allowed.begin(), allowed.end(), t) != allowed.end(); });
  if (blocking.empty()) return 1.0;
  const double margin = marginOf(scene);
  if (entersAny(scene, shrunk(boxAt(0.0), margin), blocking)) return 0.0;
  double free = 0.0, blocked = 1.0;
  for (int step = 0; step < 20; ++step) {
    const double t = 0.5 * (free + blocked);
    (entersAny(scene, shrunk(boxAt(t), margin), blocking) ? blocked : free) = t;
  }
  return free;
}

} // namespace vlf
