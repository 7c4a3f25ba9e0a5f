#pragma once
// Contact lines: where another surface stands on a triangle, passes through it
// or lies along it within a tolerance (a wall on a floor, a block's foot, an
// emitter a hair below the ceiling). Light changes abruptly across such a
// line, so the elements are cut along it (geometry/elements).
#include "geometry/scene.h"
#include "util/progress.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace vlf {

struct Contact {
  std::uint32_t triangle; // the triangle the line lies on
  glm::dvec3 from, to;    // the segment, in the triangle's plane and clipped to it
  glm::dvec2 fromUV, toUV; // the same in the triangle's barycentric (u, v)
};

// Every contact segment of every triangle, in triangle order, then in the
// order the other triangles are numbered (so the result is deterministic):
// - a boundary edge of another planar surface (an edge that surface's
//   triangles do not share) lying within `tolerance` of the triangle's plane,
//   projected onto it: the foot of a wall, the outline of a panel just off it;
// - where another triangle passes through the plane by more than `tolerance`
//   on both sides.
// A segment along the triangle's own edge is left out unless that edge is
// inside the triangle's planar surface (a seam under a wall), since nothing
// straddles it. Triangles of the triangle's own surface make no contacts.
// `progress`, if given, advances once per triangle searched.
std::vector<Contact> findContacts(const Scene& scene, double tolerance, Progress* progress = nullptr);

} // namespace vlf
