#pragma once
// Surface elements: each triangle is cut into m x m congruent sub-triangles on
// a barycentric lattice, so that a hit (triangle, u, v) maps to its element in
// constant time. The diffuse radiance of each element side is the solution.
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace vlf {

enum Side : std::uint32_t { Front = 0, Back = 1 };
// Element sides are numbered 2 * element + side.
inline std::uint32_t sideIndex(std::uint32_t element, Side side) { return 2 * element + side; }

class ElementMesh {
public:
  ElementMesh() = default;
  // Subdivides every triangle so that its elements have about the area of an
  // equilateral triangle of side elementSize (by area rather than edge length,
  // so slivers are not cut into thousands of slivers).
  ElementMesh(const Scene& scene, double elementSize);

  std::size_t size() const { return parent_.size(); }
  double elementSize() const { return elementSize_; }
  std::uint32_t subdivision(std::size_t triangle) const { return subdivision_[triangle]; }
  std::uint32_t firstElement(std::size_t triangle) const { return firstElement_[triangle]; }
  std::uint32_t parent(std::size_t element) const { return parent_[element]; }
  double area(std::size_t element) const { return area_[element]; }
  // Triangles that needed no subdivision (one element each).
  std::size_t unsubdividedTriangles() const { return unsubdivided_; }

  // The element containing barycentric position (u, v) of a triangle.
  std::uint32_t elementAt(std::size_t triangle, double u, double v) const;
  // Barycentric lattice corners (u, v) of an element within its triangle.
  std::array<glm::dvec2, 3> latticeCorners(std::size_t element) const;
  std::array<glm::dvec3, 3> corners(const Scene& scene, std::size_t element) const;
  glm::dvec3 centroid(const Scene& scene, std::size_t element) const;

private:
  double elementSize_ = 0.0;
  std::vector<std::uint32_t> subdivision_, firstElement_, parent_;
  std::vector<double> area_;
  std::size_t unsubdivided_ = 0;
};

} // namespace vlf
