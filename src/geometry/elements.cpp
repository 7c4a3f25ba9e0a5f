#include "geometry/elements.h"

#include "util/error.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vlf {

namespace {
// Lattice cell (a, b) of a triangle cut m x m: the "up" sub-triangle has
// corners (a,b), (a+1,b), (a,b+1); the "down" one (a+1,b), (a+1,b+1), (a,b+1).
// Row b holds 2 (m - b) - 1 elements, so it starts at 2 m b - b^2.
std::uint32_t localIndex(std::uint32_t m, std::uint32_t a, std::uint32_t b, bool down) {
  return 2 * m * b - b * b + 2 * a + (down ? 1 : 0);
}

constexpr std::uint32_t maxSubdivision = 4096; // 16.7 M elements in one triangle
} // namespace

ElementMesh::ElementMesh(const Scene& scene, double elementSize) : elementSize_(elementSize) {
  if (!(elementSize > 0.0) || !std::isfinite(elementSize))
    throw ParameterError("elementSize", std::to_string(elementSize) + ": must be a positive length");
  const double targetArea = std::sqrt(3.0) / 4.0 * elementSize * elementSize;
  subdivision_.resize(scene.triangleCount());
  firstElement_.resize(scene.triangleCount());
  std::uint64_t total = 0;
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    const double ratio = std::sqrt(scene.area(t) / targetArea);
    const auto m = std::uint32_t(std::clamp(std::ceil(ratio - 1e-9), 1.0, double(maxSubdivision)));
    subdivision_[t] = m;
    firstElement_[t] = std::uint32_t(total);
    total += std::uint64_t(m) * m;
    if (m == 1) ++unsubdivided_;
    if (total >= (1ull << 31))
      throw ParameterError("elementSize", std::to_string(elementSize) + ": more than 2^31 elements; use a larger size");
  }
  parent_.resize(total);
  area_.resize(total);
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    const std::uint32_t m = subdivision_[t];
    const double a = scene.area(t) / (double(m) * m);
    std::fill_n(parent_.begin() + firstElement_[t], std::size_t(m) * m, std::uint32_t(t));
    std::fill_n(area_.begin() + firstElement_[t], std::size_t(m) * m, a);
  }
}

std::uint32_t ElementMesh::elementAt(std::size_t triangle, double u, double v) const {
  const std::uint32_t m = subdivision_[triangle];
  const double x = std::clamp(u, 0.0, 1.0) * m, y = std::clamp(v, 0.0, 1.0) * m;
  // x, y >= 0: truncation is the floor, without a call into libm (this runs
  // per traced crossing and per object hit).
  const auto b = std::min(std::uint32_t(y), m - 1);
  const auto a = std::min(std::uint32_t(x), m - 1 - b);
  const bool down = (x - a) + (y - b) > 1.0 && a + b + 2 <= m;
  return firstElement_[triangle] + localIndex(m, a, b, down);
}

std::array<glm::dvec2, 3> ElementMesh::latticeCorners(std::size_t element) const {
  const std::uint32_t t = parent_[element];
  const std::uint32_t m = subdivision_[t];
  const std::uint32_t local = std::uint32_t(element) - firstElement_[t];
  // Invert the row start 2 m b - b^2 <= local: b is the largest such row.
  auto b = std::uint32_t(std::floor(m - std::sqrt(double(m) * m - local)));
  while (b > 0 && 2 * m * b - b * b > local) --b;
  while (b + 1 < m && 2 * m * (b + 1) - (b + 1) * (b + 1) <= local) ++b;
  const std::uint32_t inRow = local - (2 * m * b - b * b);
  const std::uint32_t a = inRow / 2;
  const double s = 1.0 / m;
  if (inRow % 2 == 0) return {glm::dvec2(a * s, b * s), glm::dvec2((a + 1) * s, b * s), glm::dvec2(a * s, (b + 1) * s)};
  return {glm::dvec2((a + 1) * s, b * s), glm::dvec2((a + 1) * s, (b + 1) * s), glm::dvec2(a * s, (b + 1) * s)};
}

std::array<glm::dvec3, 3> ElementMesh::corners(const Scene& scene, std::size_t element) const {
  const std::uint32_t t = parent_[element];
  const glm::dvec3 p0 = scene.vertex(t, 0), e1 = scene.vertex(t, 1) - p0, e2 = scene.vertex(t, 2) - p0;
  std::array<glm::dvec3, 3> result;
  const auto lattice = latticeCorners(element);
  for (int c = 0; c < 3; ++c) result[c] = p0 + lattice[c].x * e1 + lattice[c].y * e2;
  return result;
}

glm::dvec3 ElementMesh::centroid(const Scene& scene, std::size_t element) const {
  const auto c = corners(scene, element);
  return (c[0] + c[1] + c[2]) / 3.0;
}

} // namespace vlf
