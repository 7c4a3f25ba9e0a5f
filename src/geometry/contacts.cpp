#include "geometry/contacts.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

namespace vlf {

namespace {

// Barycentric (u, v) within this of a triangle's edge counts as on it.
constexpr double onEdge = 1e-7;

// Which edges (corner k to corner k + 1) of each triangle are not shared with
// another triangle of its planar surface. Endpoints are matched by position,
// quantised relative to the scene's size, so that meshes with duplicated
// vertices are read the same as indexed ones.
std::vector<std::array<bool, 3>> surfaceBoundaryEdges(const Scene& scene, const std::vector<std::uint32_t>& surface) {
  const Bounds bounds = scene.bounds();
  const double scale = std::max(bounds.radius(), 1e-300);
  using Point = std::array<std::int64_t, 3>;
  const auto quantise = [&](const glm::dvec3& p) {
    const glm::dvec3 q = (p - bounds.centre()) / scale * 1e9;
    return Point{std::llround(q.x), std::llround(q.y), std::llround(q.z)};
  };
  std::map<std::tuple<std::uint32_t, Point, Point>, int> uses;
  const auto key = [&](std::size_t t, int k) {
    Point a = quantise(scene.vertex(t, k)), b = quantise(scene.vertex(t, (k + 1) % 3));
    if (b < a) std::swap(a, b);
    return std::make_tuple(surface[t], a, b);
  };
  for (std::size_t t = 0; t < scene.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) ++uses[key(t, k)];
  std::vector<std::array<bool, 3>> boundary(scene.triangleCount());
  for (std::size_t t = 0; t < scene.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) boundary[t][k] = uses[key(t, k)] == 1;
  return boundary;
}

// Triangles binned by their bounding boxes (grown by the tolerance) in a
// uniform grid, so that each triangle meets only its neighbours.
class TriangleGrid {
public:
  TriangleGrid(const Scene& scene, double margin) : margin_(margin) {
    const Bounds bounds = scene.bounds();
    lower_ = bounds.lower - margin;
    const glm::dvec3 extent = bounds.upper - bounds.lower + 2.0 * margin;
    const double longest = std::max({extent.x, extent.y, extent.z, 1e-300});
    const int cellsAlong = std::clamp(int(std::cbrt(double(scene.triangleCount()))), 1, 128);
    cellSize_ = longest / cellsAlong;
    dims_ = glm::ivec3(glm::max(glm::dvec3(1.0), glm::ceil(extent / cellSize_)));
    std::vector<std::uint32_t> counts(std::size_t(dims_.x) * dims_.y * dims_.z + 1, 0);
    forEachCell(scene, [&](std::size_t, std::size_t cell) { ++counts[cell + 1]; });
    for (std::size_t c = 1; c < counts.size(); ++c) counts[c] += counts[c - 1];
    start_ = counts;
    members_.resize(counts.back());
    forEachCell(scene, [&](std::size_t t, std::size_t cell) { members_[counts[cell]++] = std::uint32_t(t); });
  }

  // The triangles sharing a cell with triangle t, each once, in order.
  std::vector<std::uint32_t> neighbours(const Scene& scene, std::size_t t) const {
    std::vector<std::uint32_t> result;
    forCellsOf(scene, t, [&](std::size_t cell) {
      result.insert(result.end(), members_.begin() + start_[cell], members_.begin() + start_[cell + 1]);
    });
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
  }

private:
  template <class Visit> void forCellsOf(const Scene& scene, std::size_t t, Visit&& visit) const {
    glm::dvec3 lo = scene.vertex(t, 0), hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = glm::min(lo, scene.vertex(t, k));
      hi = glm::max(hi, scene.vertex(t, k));
    }
    const glm::ivec3 a = cellOf(lo - margin_), b = cellOf(hi + margin_);
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x) visit((std::size_t(z) * dims_.y + y) * dims_.x + x);
  }
  template <class Visit> void forEachCell(const Scene& scene, Visit&& visit) const {
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) forCellsOf(scene, t, [&](std::size_t cell) { visit(t, cell); });
  }
  glm::ivec3 cellOf(const glm::dvec3& p) const {
    return glm::clamp(glm::ivec3(glm::floor((p - lower_) / cellSize_)), glm::ivec3(0), dims_ - 1);
  }

  double margin_, cellSize_ = 1.0;
  glm::dvec3 lower_{0.0};
  glm::ivec3 dims_{1};
  std::vector<std::uint32_t> start_, members_;
};

// A triangle's plane and barycentric frame.
struct Frame {
  glm::dvec3 origin, e1, e2, normal;
  glm::dvec3 dual1, dual2; // dot with (p - origin) gives u and v for p in the plane

  Frame(const Scene& scene, std::size_t t)
      : origin(scene.vertex(t, 0)), e1(scene.vertex(t, 1) - origin), e2(scene.vertex(t, 2) - origin),
        normal(scene.normal(t)) {
    const double a = glm::dot(e1, e1), b = glm::dot(e1, e2), c = glm::dot(e2, e2), det = a * c - b * b;
    dual1 = (c * e1 - b * e2) / det;
    dual2 = (a * e2 - b * e1) / det;
  }
  double height(const glm::dvec3& p) const { return glm::dot(normal, p - origin); }
  glm::dvec2 uv(const glm::dvec3& p) const { return {glm::dot(dual1, p - origin), glm::dot(dual2, p - origin)}; }
  glm::dvec3 at(const glm::dvec2& uv) const { return origin + uv.x * e1 + uv.y * e2; }
};

// The part of segment ab (barycentric) inside the triangle u, v >= 0,
// u + v <= 1, grown by the edge tolerance (Liang-Barsky).
std::optional<std::array<glm::dvec2, 2>> clipToTriangle(const glm::dvec2& a, const glm::dvec2& b) {
  double t0 = 0.0, t1 = 1.0;
  const glm::dvec2 d = b - a;
  // Each edge as f(p) = g + dot(h, p) >= 0.
  const std::array<std::pair<double, glm::dvec2>, 3> edges{
      {{onEdge, {1.0, 0.0}}, {onEdge, {0.0, 1.0}}, {1.0 + onEdge, {-1.0, -1.0}}}};
  for (const auto& [g, h] : edges) {
    const double f = g + glm::dot(h, a), df = glm::dot(h, d);
    if (df == 0.0) {
      if (f < 0.0) return std::nullopt;
    } else if (df > 0.0) {
      t0 = std::max(t0, -f / df);
    } else {
      t1 = std::min(t1, -f / df);
    }
  }
  if (t0 >= t1) return std::nullopt;
  return std::array<glm::dvec2, 2>{a + t0 * d, a + t1 * d};
}

// Whether both points lie on edge k of the triangle (0: v = 0, 1: u + v = 1,
// 2: u = 0, matching corner k to k + 1).
bool onTriangleEdge(int k, const glm::dvec2& a, const glm::dvec2& b) {
  const auto distance = [k](const glm::dvec2& p) { return k == 0 ? p.y : k == 1 ? 1.0 - p.x - p.y : p.x; };
  return std::abs(distance(a)) <= onEdge && std::abs(distance(b)) <= onEdge;
}

// Where triangle w passes through the plane, if it reaches beyond the
// tolerance on both sides: the two points where its edges cross it.
std::optional<std::array<glm::dvec3, 2>> crossingSegment(const Scene& scene, std::size_t w, const Frame& plane,
                                                         double tolerance) {
  std::array<double, 3> h;
  for (int k = 0; k < 3; ++k) h[k] = plane.height(scene.vertex(w, k));
  if (*std::max_element(h.begin(), h.end()) <= tolerance || *std::min_element(h.begin(), h.end()) >= -tolerance)
    return std::nullopt;
  std::array<glm::dvec3, 2> ends;
  int found = 0;
  for (int k = 0; k < 3 && found < 2; ++k) {
    const double a = h[k], b = h[(k + 1) % 3];
    if (a == 0.0) ends[found++] = scene.vertex(w, k);
    else if ((a < 0.0) != (b < 0.0) && b != 0.0)
      ends[found++] = scene.vertex(w, k) + a / (a - b) * (scene.vertex(w, (k + 1) % 3) - scene.vertex(w, k));
  }
  if (found < 2) return std::nullopt;
  return ends;
}

} // namespace

std::vector<Contact> findContacts(const Scene& scene, double tolerance) {
  const std::vector<std::uint32_t> surface = planarSurfaces(scene);
  const std::vector<std::array<bool, 3>> boundary = surfaceBoundaryEdges(scene, surface);
  const TriangleGrid grid(scene, tolerance);
  // Shorter segments are a touch at a corner, not a line.
  const double shortest = 1e-6 * scene.bounds().radius();

  std::vector<std::vector<Contact>> perTriangle(scene.triangleCount());
  tbb::parallel_for(std::size_t(0), scene.triangleCount(), [&](std::size_t t) {
    const Frame frame(scene, t);
    auto add = [&](const glm::dvec3& a, const glm::dvec3& b) {
      const auto clipped = clipToTriangle(frame.uv(a), frame.uv(b));
      if (!clipped) return;
      const glm::dvec3 from = frame.at((*clipped)[0]), to = frame.at((*clipped)[1]);
      if (glm::distance(from, to) <= shortest) return;
      for (int k = 0; k < 3; ++k)
        if (boundary[t][k] && onTriangleEdge(k, (*clipped)[0], (*clipped)[1])) return; // nothing beyond to straddle
      perTriangle[t].push_back({std::uint32_t(t), from, to, (*clipped)[0], (*clipped)[1]});
    };
    for (const std::uint32_t w : grid.neighbours(scene, t)) {
      if (surface[w] == surface[t]) continue;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 p = scene.vertex(w, k), q = scene.vertex(w, (k + 1) % 3);
        if (boundary[w][k] && std::abs(frame.height(p)) <= tolerance && std::abs(frame.height(q)) <= tolerance)
          add(p, q); // uv() reads the point projected onto the plane
      }
      if (const auto crossing = crossingSegment(scene, w, frame, tolerance)) add((*crossing)[0], (*crossing)[1]);
    }
  });
  std::vector<Contact> contacts;
  for (const auto& list : perTriangle) contacts.insert(contacts.end(), list.begin(), list.end());
  return contacts;
}

} // namespace vlf
