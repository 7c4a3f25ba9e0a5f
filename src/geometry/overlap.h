#pragma once
// Whether a box enters the static scene's triangles, and how far a box may
// move before it does: what keeps a dragged object out of the walls.
#include "geometry/scene.h"

#include <functional>
#include <vector>

namespace vlf {

// Whether the open box (lower, upper) and the closed triangle (a, b, c)
// share a point: no separating axis among the box's three, the triangle's
// normal and their nine cross products. A box that only touches the
// triangle does not overlap it.
bool boxOverlapsTriangle(const Bounds& box, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// The scene's triangles that `box`, shrunk by 1e-6 of the scene's bounding
// diagonal on every side, overlaps: a box resting on a surface, to rounding,
// does not enter it.
std::vector<std::size_t> trianglesEntered(const Scene& scene, const Bounds& box);

// The smallest box holding `box` and `box` moved by `move`: every position
// of the box along the move lies in it.
Bounds sweep(const Bounds& box, const glm::dvec3& move);

// The largest t in [0, 1], to 2^-20, such that boxAt(t) enters none of the
// scene's triangles but those of `allowed` (trianglesEntered's rule).
// Exact when the box grows with t (sweep(box, t * move)), so that once it
// enters a triangle it stays in; 0 when boxAt(0) already enters one.
double freeFraction(const Scene& scene, const std::function<Bounds(double)>& boxAt,
                    const std::vector<std::size_t>& allowed);

} // namespace vlf
