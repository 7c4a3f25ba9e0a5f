#include "geometry/contacts.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <tuple>
#include <optional>

namespace vlf {

namespace {

// Barycentric (u, v) within this of a triangle's edge counts as on it.
constexpr double onEdge = 1e-7;

// Neighbouring facets of one smooth surface (a finely tessellated sphere)
// bend by less than this between them (cosine of 30 degrees): they are one
// surface to the contacts, not a surface touching another.
constexpr double smoothCosine = 0.866;

// How each triangle's edges (corner k to corner k + 1) are shared. Endpoints
// are matched by position, quantised relative to the scene's size, so that
// meshes with duplicated vertices are read the same as indexed ones.
struct EdgeSharing {
  // Whether the edge is not shared with another triangle of the same planar surface.
  std::vector<std::array<bool, 3>> boundary;
  // Per triangle: its smooth surface, triangles joined across shared edges
  // with one material and normals within smoothCosine (their smallest index).
  std::vector<std::uint32_t> smooth;
};

EdgeSharing shareEdges(const Scene& scene, const std::vector<std::uint32_t>& surface) {
  const Bounds bounds = scene.bounds();
  const double scale = std::max(bounds.radius(), 1e-300);
  using Point = std::array<std::int64_t, 3>;
  const auto quantise = [&](const glm::dvec3& p) {
    const glm::dvec3 q = (p - bounds.centre()) / scale * 1e9;
    return Point{std::llround(q.x), std::llround(q.y), std::llround(q.z)};
  };
  struct Use {
    Point a, b;
    std::uint32_t triangle;
    int corner;
    bool operator<(const Use& o) const { return std::tie(a, b, triangle, corner) < std::tie(o.a, o.b, o.triangle, o.corner); }
  };
  std::vector<Use> uses(3 * scene.triangleCount());
  tbb::parallel_for(std::uint32_t(0), std::uint32_t(scene.triangleCount()), [&](std::uint32_t t) {
    for (int k = 0; k < 3; ++k) {
      Point a = quantise(scene.vertex(t, k)), b = quantise(scene.vertex(t, (k + 1) % 3));
      if (b < a) std::swap(a, b);
      uses[3 * std::size_t(t) + k] = {a, b, t, k};
    }
  });
  tbb::parallel_sort(uses.begin(), uses.end()); // the uses are distinct: one order for any thread count

  EdgeSharing sharing{std::vector<std::array<bool, 3>>(scene.triangleCount(), {true, true, true}),
                      std::vector<std::uint32_t>(scene.triangleCount())};
  std::vector<std::uint32_t>& parent = sharing.smooth;
  for (std::uint32_t t = 0; t < parent.size(); ++t) parent[t] = t;
  const auto root = [&](std::uint32_t t) {
    while (parent[t] != t) t = parent[t] = parent[parent[t]];
    return t;
  };
  for (std::size_t first = 0, last; first < uses.size(); first = last) {
    for (last = first + 1; last < uses.size() && uses[last].a == uses[first].a && uses[last].b == uses[first].b; ++last) {}
    for (std::size_t i = first; i < last; ++i)
      for (std::size_t j = first; j < last; ++j) {
        const std::uint32_t s = uses[i].triangle, t = uses[j].triangle;
        if (i == j) continue;
        if (surface[s] == surface[t]) sharing.boundary[s][uses[i].corner] = false;
        if (scene.triangleMaterial[s] == scene.triangleMaterial[t] &&
            glm::dot(scene.normal(s), scene.normal(t)) > smoothCosine) {
          const std::uint32_t a = root(s), b = root(t);
          parent[std::max(a, b)] = std::min(a, b);
        }
      }
  }
  for (std::uint32_t t = 0; t < parent.size(); ++t) parent[t] = root(t);
  return sharing;
}

// An axis-aligned box.
struct Box {
  glm::dvec3 lo, hi;
};

// Triangles binned by their bounding boxes in a uniform grid of one cell
// size; only occupied cells are stored (sorted keys), so a fine grid over a
// large scene costs what its triangles cover.
class GridLevel {
public:
  GridLevel(const glm::dvec3& lower, double cell) : lower_(lower), cell_(cell) {}

  // Each cell's triangles in order of their group, so that a query can pass
  // over its own group's in one step.
  void build(const std::vector<Box>& boxes, const std::vector<std::uint32_t>& triangles,
             const std::vector<std::uint32_t>& group) {
    // Every (cell, group, triangle), written in parallel at offsets counted
    // first and sorted in parallel: a million triangles' entries took seconds
    // in one thread. The entries are distinct, so the order is the same for
    // any thread count.
    std::vector<std::uint64_t> offset(triangles.size() + 1, 0);
    tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t i) {
      const glm::u64vec3 span = cellOf(boxes[triangles[i]].hi) - cellOf(boxes[triangles[i]].lo) + std::uint64_t(1);
      offset[i + 1] = span.x * span.y * span.z;
    });
    std::partial_sum(offset.begin(), offset.end(), offset.begin());
    std::vector<std::tuple<std::uint64_t, std::uint32_t, std::uint32_t>> entries(offset.back());
    tbb::parallel_for(std::size_t(0), triangles.size(), [&](std::size_t i) {
      const std::uint32_t t = triangles[i];
      const glm::u64vec3 a = cellOf(boxes[t].lo), b = cellOf(boxes[t].hi);
      std::uint64_t k = offset[i];
      for (std::uint64_t z = a.z; z <= b.z; ++z)
        for (std::uint64_t y = a.y; y <= b.y; ++y)
          for (std::uint64_t x = a.x; x <= b.x; ++x) entries[k++] = {key({x, y, z}), group[t], t};
    });
    tbb::parallel_sort(entries.begin(), entries.end());
    groups_.reserve(entries.size());
    members_.reserve(entries.size());
    for (std::size_t k = 0; k < entries.size(); ++k) {
      if (k == 0 || std::get<0>(entries[k]) != std::get<0>(entries[k - 1])) {
        keys_.push_back(std::get<0>(entries[k]));
        start_.push_back(std::uint32_t(k));
      }
      groups_.push_back(std::get<1>(entries[k]));
      members_.push_back(std::get<2>(entries[k]));
    }
    start_.push_back(std::uint32_t(members_.size()));
  }

  // Every triangle of another group than `own` in a cell that `box` touches
  // (with repeats).
  void collect(const Box& box, std::uint32_t own, std::vector<std::uint32_t>& into) const {
    if (keys_.empty()) return;
    const glm::u64vec3 a = cellOf(box.lo), b = cellOf(box.hi);
    const glm::u64vec3 span = b - a + std::uint64_t(1);
    const auto take = [&](std::size_t k) {
      const auto first = groups_.begin() + start_[k], last = groups_.begin() + start_[k + 1];
      const auto [ownFirst, ownLast] = std::equal_range(first, last, own);
      const auto member = [&](auto g) { return members_.begin() + (g - groups_.begin()); };
      into.insert(into.end(), member(first), member(ownFirst));
      into.insert(into.end(), member(ownLast), member(last));
    };
    if (double(span.x) * double(span.y) * double(span.z) > double(keys_.size())) {
      // A box over more cells than are occupied (a floor in a fine grid): read the occupied ones.
      for (std::size_t k = 0; k < keys_.size(); ++k) {
        const glm::u64vec3 c = coordinates(keys_[k]);
        if (glm::all(glm::greaterThanEqual(c, a)) && glm::all(glm::lessThanEqual(c, b))) take(k);
      }
      return;
    }
    for (std::uint64_t z = a.z; z <= b.z; ++z)
      for (std::uint64_t y = a.y; y <= b.y; ++y)
        for (std::uint64_t x = a.x; x <= b.x; ++x) {
          const auto found = std::lower_bound(keys_.begin(), keys_.end(), key({x, y, z}));
          if (found != keys_.end() && *found == key({x, y, z})) take(std::size_t(found - keys_.begin()));
        }
  }

  // Cells along an axis of the box, at most.
  double cellsAcross(const Box& box) const {
    const glm::dvec3 extent = box.hi - box.lo;
    return std::max({extent.x, extent.y, extent.z}) / cell_;
  }

private:
  static constexpr int bits = 21; // per axis; cells are at least 2^-20 of the scene
  static std::uint64_t key(const glm::u64vec3& c) { return (c.z << (2 * bits)) | (c.y << bits) | c.x; }
  static glm::u64vec3 coordinates(std::uint64_t k) {
    const std::uint64_t mask = (std::uint64_t(1) << bits) - 1;
    return {k & mask, (k >> bits) & mask, k >> (2 * bits)};
  }
  glm::u64vec3 cellOf(const glm::dvec3& p) const {
    const glm::dvec3 c = glm::clamp(glm::floor((p - lower_) / cell_), 0.0, double((1 << bits) - 1));
    return glm::u64vec3(c);
  }

  glm::dvec3 lower_;
  double cell_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> start_, groups_, members_;
};

// Triangles binned by their bounding boxes (grown by the tolerance), so that
// each triangle meets only its neighbours. Two grids: a fine one, cells the
// size of the median grown box, for the triangles that span a few of its
// cells (a finely tessellated sphere would put thousands of triangles in one
// cell of a grid sized by the scene, and their pairs grow as their square;
// cells half as large made 3-4 times the entries to sort), and a
// coarse one, sized by the scene, for the large ones (floors, walls), which
// would cover too many fine cells.
class TriangleGrid {
public:
  TriangleGrid(const Scene& scene, double margin, std::vector<std::uint32_t> group)
      : TriangleGrid(grownBoxes(scene, margin), {scene.bounds().lower - margin, scene.bounds().upper + margin},
                     std::move(group)) {}

  // The triangles of other groups sharing a cell with triangle t, each once, in order.
  std::vector<std::uint32_t> neighbours(std::size_t t) const {
    std::vector<std::uint32_t> result;
    fine_.collect(boxes_[t], group_[t], result);
    coarse_.collect(boxes_[t], group_[t], result);
    std::sort(result.begin(), result.end());
    result.erase(std::unique(result.begin(), result.end()), result.end());
    return result;
  }

private:
  // `all`: the scene's bounds, grown alike.
  TriangleGrid(std::vector<Box> boxes, const Box& all, std::vector<std::uint32_t> group)
      : group_(std::move(group)), boxes_(std::move(boxes)), fine_(all.lo, fineCell(boxes_, all)),
        coarse_(all.lo, longest(all) / std::clamp(int(std::cbrt(double(boxes_.size()))), 1, 128)) {
    std::vector<std::uint32_t> small, large;
    for (std::uint32_t t = 0; t < boxes_.size(); ++t) (fine_.cellsAcross(boxes_[t]) <= 8.0 ? small : large).push_back(t);
    fine_.build(boxes_, small, group_);
    coarse_.build(boxes_, large, group_);
  }

  static std::vector<Box> grownBoxes(const Scene& scene, double margin) {
    std::vector<Box> boxes(scene.triangleCount());
    for (std::size_t t = 0; t < boxes.size(); ++t) {
      Box box{scene.vertex(t, 0), scene.vertex(t, 0)};
      for (int k = 1; k < 3; ++k) {
        box.lo = glm::min(box.lo, scene.vertex(t, k));
        box.hi = glm::max(box.hi, scene.vertex(t, k));
      }
      boxes[t] = {box.lo - margin, box.hi + margin};
    }
    return boxes;
  }
  static double longest(const Box& box) {
    const glm::dvec3 extent = box.hi - box.lo;
    return std::max({extent.x, extent.y, extent.z, 1e-300});
  }
  static double fineCell(const std::vector<Box>& boxes, const Box& all) {
    if (boxes.empty()) return longest(all);
    std::vector<double> sizes(boxes.size());
    for (std::size_t t = 0; t < sizes.size(); ++t) sizes[t] = longest(boxes[t]);
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    return std::max(sizes[sizes.size() / 2], longest(all) * 0x1p-20);
  }

  std::vector<std::uint32_t> group_;
  std::vector<Box> boxes_;
  GridLevel fine_, coarse_;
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

std::vector<Contact> findContacts(const Scene& scene, double tolerance, Progress* progress) {
  const std::vector<std::uint32_t> surface = planarSurfaces(scene);
  const EdgeSharing sharing = shareEdges(scene, surface);
  const std::vector<std::array<bool, 3>>& boundary = sharing.boundary;
  // A triangle meets only those of other smooth surfaces (a planar surface is
  // one or part of one).
  const TriangleGrid grid(scene, tolerance, sharing.smooth);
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
    for (const std::uint32_t w : grid.neighbours(t)) {
      if (surface[w] == surface[t]) continue;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 p = scene.vertex(w, k), q = scene.vertex(w, (k + 1) % 3);
        if (boundary[w][k] && std::abs(frame.height(p)) <= tolerance && std::abs(frame.height(q)) <= tolerance)
          add(p, q); // uv() reads the point projected onto the plane
      }
      if (const auto crossing = crossingSegment(scene, w, frame, tolerance)) add((*crossing)[0], (*crossing)[1]);
    }
    if (progress) progress->advance();
  });
  std::vector<Contact> contacts;
  for (const auto& list : perTriangle) contacts.insert(contacts.end(), list.begin(), list.end());
  return contacts;
}

} // namespace vlf
