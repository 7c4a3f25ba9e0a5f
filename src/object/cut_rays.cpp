#include "object/cut_rays.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vlf {

namespace {

constexpr std::uint32_t background = std::numeric_limits<std::uint32_t>::max();

// One crossing of a ray with the object: its depth along +w from the
// window plane, and the cell's sides facing -w (met first) and +w.
struct ObjectHit {
  std::uint32_t ray;
  double depth;
  std::uint32_t towardsMinus, towardsPlus;
  bool operator<(const ObjectHit& o) const { return ray != o.ray ? ray < o.ray : depth < o.depth; }
};

struct CouplingChange {
  std::uint64_t key; // (lower side << 32) | higher side
  std::int32_t count;
};

// An object cell: its triangle and its corners' barycentric lattice
// positions there. Projection is linear, so a grid projects the mesh's
// vertices once and each cell's corners follow from its triangle's.
struct ObjectCell {
  std::uint32_t triangle;
  std::array<glm::dvec2, 3> lattice;
  glm::dvec3 normal;
};

// A point on a grid: ray (i, j) at (i, j), and the depth along +w from the window plane.
struct Projected {
  glm::dvec2 q;
  double depth;
};

Projected project(const SubfieldGrid& grid, const glm::dvec3& p) {
  return {grid.cellPosition(p) - 0.5, glm::dot(p - grid.centre, grid.w) + grid.radius};
}

// Per pair, the changes it makes: couplings, escapes, object crossings.
struct Tally {
  std::vector<std::int32_t> escapes;
  std::vector<std::uint32_t> crossings;
  std::uint64_t cutRays = 0, hits = 0;
};

// Whether a ray centre exactly on edge a -> b of a counter-clockwise
// triangle belongs to it: the reversed edge gets the opposite answer, so of
// two cells sharing the edge exactly one takes the ray.
bool ownsEdge(const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 e = b - a;
  return e.y < 0.0 || (e.y == 0.0 && e.x > 0.0);
}

// ceil and floor to int without a call into libm (no SSE4.1 rounding in the
// baseline x86-64 this builds for).
int ceilToInt(double x) {
  const int i = int(x);
  return i + (x > i);
}
int floorToInt(double x) {
  const int i = int(x);
  return i - (x < i);
}

double edgeFunction(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Appends the crossings of the rays of `grid` with one cell.
void rasterise(const SubfieldGrid& grid, const std::array<Projected, 3>& triangle, const ObjectCell& cell,
               std::uint32_t cellIndex, std::size_t staticSides, std::vector<ObjectHit>& hits) {
  std::array<glm::dvec2, 3> q;
  std::array<double, 3> depth;
  for (std::size_t k = 0; k < 3; ++k) {
    const glm::dvec2 b = cell.lattice[k];
    const double a0 = 1.0 - b.x - b.y;
    q[k] = a0 * triangle[0].q + b.x * triangle[1].q + b.y * triangle[2].q;
    depth[k] = a0 * triangle[0].depth + b.x * triangle[1].depth + b.y * triangle[2].depth;
  }
  double area = edgeFunction(q[0], q[1], q[2]);
  if (area == 0.0) return; // edge-on: no ray crosses it
  if (area < 0.0) {
    std::swap(q[1], q[2]);
    std::swap(depth[1], depth[2]);
    area = -area;
  }
  const int n = grid.resolution;
  const glm::dvec2 lo = glm::min(q[0], glm::min(q[1], q[2])), hi = glm::max(q[0], glm::max(q[1], q[2]));
  if (hi.x < 0.0 || hi.y < 0.0 || lo.x > n - 1 || lo.y > n - 1) return;
  const int i0 = std::max(0, ceilToInt(lo.x)), i1 = std::min(n - 1, floorToInt(hi.x));
  const int j0 = std::max(0, ceilToInt(lo.y)), j1 = std::min(n - 1, floorToInt(hi.y));
  if (i0 > i1 || j0 > j1) return; // between the rays
  const Side plus = glm::dot(cell.normal, grid.w) >= 0.0 ? Front : Back;
  const Side minus = plus == Front ? Back : Front;
  const auto towardsPlus = std::uint32_t(staticSides + sideIndex(cellIndex, plus));
  const auto towardsMinus = std::uint32_t(staticSides + sideIndex(cellIndex, minus));
  const bool owns[3] = {ownsEdge(q[1], q[2]), ownsEdge(q[2], q[0]), ownsEdge(q[0], q[1])};
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const glm::dvec2 p(i, j);
      // Edge k is the one opposite corner k; its function is corner k's weight.
      const double e[3] = {edgeFunction(q[1], q[2], p), edgeFunction(q[2], q[0], p), edgeFunction(q[0], q[1], p)};
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k) inside = e[k] > 0.0 || (e[k] == 0.0 && owns[k]);
      if (!inside) continue;
      const double d = (e[0] * depth[0] + e[1] * depth[1] + e[2] * depth[2]) / area;
      hits.push_back({std::uint32_t(j * n + i), d, towardsMinus, towardsPlus});
    }
}

class PairCutter {
public:
  PairCutter(const Scene& scene, const LightField& field, const std::vector<glm::dvec3>& triangleNormals,
             const std::vector<double>& triangleOffsets)
      : scene_(scene), field_(field), normals_(triangleNormals), offsets_(triangleOffsets) {}

  // The changes one subfield's rays make when the object crosses them.
  void cut(const Subfield& subfield, std::vector<ObjectHit>& hits, Tally& tally,
           std::vector<CouplingChange>& couplings) const {
    std::sort(hits.begin(), hits.end());
    Links links;
    for (std::size_t begin = 0; begin < hits.size();) {
      std::size_t end = begin;
      while (end < hits.size() && hits[end].ray == hits[begin].ray) ++end;
      cutRay(subfield, hits.data() + begin, hits.data() + end, tally, links);
      begin = end;
    }
    couplings = std::move(links.removed);
    couplings.insert(couplings.end(), links.made.begin(), links.made.end());
  }

private:
  // Depth along +w of static crossing `element` on the ray from `origin`: the
  // ray meets its triangle's plane there.
  double staticDepth(std::uint32_t element, const glm::dvec3& origin, const glm::dvec3& w) const {
    const std::uint32_t t = field_.elements.parent(element);
    const double cosine = glm::dot(normals_[t], w);
    if (std::abs(cosine) > 1e-12) return (offsets_[t] - glm::dot(normals_[t], origin)) / cosine;
    return glm::dot(field_.elements.centroid(scene_, element) - origin, w); // grazing: any point of the element
  }

  // The static links a pair's rays lose, and the links to and between the
  // object's sides they gain. Neighbouring rays mostly lose the same static
  // link (an element spans several rays), so a loss repeating the last one is
  // merged with it; the links made each involve an object side, which a ray
  // or two cross, and are kept as they come.
  struct Links {
    std::vector<CouplingChange> removed, made;
  };

  static void link(std::uint32_t a, std::uint32_t b, std::int32_t sign, Tally& tally, Links& links) {
    if (a == background && b == background) return;
    if (a == background || b == background) {
      tally.escapes[a == background ? b : a] += sign;
      return;
    }
    const std::uint64_t key = std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
    if (sign > 0) {
      links.made.push_back({key, sign});
    } else if (!links.removed.empty() && links.removed.back().key == key) {
      links.removed.back().count += sign;
    } else {
      links.removed.push_back({key, sign});
    }
  }

  void cutRay(const Subfield& subfield, const ObjectHit* first, const ObjectHit* last, Tally& tally,
              Links& couplings) const {
    const SubfieldGrid& grid = subfield.grid;
    const std::uint32_t ray = first->ray;
    const int n = grid.resolution;
    const glm::dvec3 origin = grid.rayOrigin(int(ray % std::uint32_t(n)), int(ray / std::uint32_t(n)));
    const std::uint32_t begin = subfield.rayStart[ray], end = subfield.rayStart[ray + 1];
    // The side of static crossing k that faces +w, and the one facing -w.
    // (transport.cpp's rule: the front faces d when normal . d >= 0).
    auto facing = [&](std::uint32_t k, bool plus) {
      const std::uint32_t e = subfield.crossings[k];
      const glm::dvec3 d = plus ? grid.w : -grid.w;
      return sideIndex(e, glm::dot(normals_[field_.elements.parent(e)], d) >= 0.0 ? Front : Back);
    };
    ++tally.cutRays;
    const ObjectHit* hit = first;
    // Gap g lies between static crossings g - 1 and g (the background beyond the ends).
    for (std::uint32_t g = begin; g <= end && hit != last; ++g) {
      const double gapEnd = g < end ? staticDepth(subfield.crossings[g], origin, grid.w)
                                    : std::numeric_limits<double>::infinity();
      if (hit->depth >= gapEnd) continue;
      const std::uint32_t upstream = g > begin ? facing(g - 1, true) : background;
      const std::uint32_t downstream = g < end ? facing(g, false) : background;
      link(upstream, downstream, -1, tally, couplings);
      std::uint32_t previous = upstream;
      for (; hit != last && hit->depth < gapEnd; ++hit) {
        link(previous, hit->towardsMinus, +1, tally, couplings);
        previous = hit->towardsPlus;
        ++tally.crossings[(hit->towardsPlus - std::uint32_t(field_.transport.sides())) / 2];
        ++tally.hits;
      }
      link(previous, downstream, +1, tally, couplings);
    }
  }

  const Scene& scene_;
  const LightField& field_;
  const std::vector<glm::dvec3>& normals_;
  const std::vector<double>& offsets_;
};

} // namespace

void CutTransport::addProduct(const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& y) const {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sides(), 512), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t r = rows.begin(); r != rows.end(); ++r) {
      glm::dvec3 sum(0.0);
      for (std::uint64_t k = rowStart[r]; k < rowStart[r + 1]; ++k) sum += double(count[k]) * x[column[k]];
      y[r] += sum;
    }
  });
}

CutTransport cutTransport(const Scene& scene, const LightField& field, const DynamicObject& object) {
  CutTransport cut;
  const ElementMesh& cells = object.cells();
  cut.staticSides = field.transport.sides();
  cut.objectSides = 2 * cells.size();

  const Scene& mesh = object.mesh();
  std::vector<ObjectCell> objectCells(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c)
    objectCells[c] = {cells.parent(c), cells.latticeCorners(c), object.triangleNormal(cells.parent(c))};
  std::vector<glm::dvec3> normals(scene.triangleCount());
  std::vector<double> offsets(scene.triangleCount());
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    normals[t] = scene.normal(t);
    offsets[t] = glm::dot(normals[t], scene.vertex(t, 0));
  }
  const PairCutter cutter(scene, field, normals, offsets);

  // Pairs in parallel; the tallies are integers, so their sums do not depend
  // on the order, and the coupling lists are merged in pair order.
  tbb::combinable<Tally> tallies([&] {
    return Tally{std::vector<std::int32_t>(cut.sides(), 0), std::vector<std::uint32_t>(cells.size(), 0)};
  });
  std::vector<std::vector<CouplingChange>> perPair(field.subfields.size());
  const double reach = object.radius();
  tbb::parallel_for(std::size_t(0), field.subfields.size(), [&](std::size_t p) {
    const Subfield& subfield = field.subfields[p];
    const SubfieldGrid& grid = subfield.grid;
    // The object's bounding circle on the grid: nothing outside the window.
    const glm::dvec2 centre = grid.cellPosition(object.centre()) - 0.5;
    const double r = reach / grid.spacing();
    if (centre.x + r < 0.0 || centre.y + r < 0.0 || centre.x - r > grid.resolution - 1 ||
        centre.y - r > grid.resolution - 1)
      return;
    std::vector<Projected> vertices(mesh.positions.size());
    for (std::size_t v = 0; v < vertices.size(); ++v) vertices[v] = project(grid, mesh.positions[v]);
    std::vector<ObjectHit> hits;
    for (std::size_t c = 0; c < objectCells.size(); ++c) {
      const glm::uvec3& t = mesh.triangles[objectCells[c].triangle];
      rasterise(grid, {vertices[t[0]], vertices[t[1]], vertices[t[2]]}, objectCells[c], std::uint32_t(c),
                cut.staticSides, hits);
    }
    cutter.cut(subfield, hits, tallies.local(), perPair[p]);
  });

  cut.escapeChange.assign(cut.sides(), 0);
  cut.objectCrossings.assign(cells.size(), 0);
  tallies.combine_each([&](const Tally& t) {
    for (std::size_t x = 0; x < cut.sides(); ++x) cut.escapeChange[x] += t.escapes[x];
    for (std::size_t c = 0; c < cells.size(); ++c) cut.objectCrossings[c] += t.crossings[c];
    cut.cutRays += t.cutRays;
    cut.objectHits += t.hits;
  });

  // Both halves, bucketed by row (a counting sort).
  struct Entry {
    std::uint32_t column;
    std::int32_t count;
  };
  const std::size_t sides = cut.sides();
  std::vector<std::uint64_t> bucketStart(sides + 1, 0);
  for (const auto& list : perPair)
    for (const CouplingChange& c : list) {
      ++bucketStart[(c.key >> 32) + 1];
      ++bucketStart[(c.key & 0xFFFFFFFFu) + 1];
    }
  for (std::size_t x = 0; x < sides; ++x) bucketStart[x + 1] += bucketStart[x];
  std::vector<Entry> buckets(bucketStart[sides]);
  {
    std::vector<std::uint64_t> cursor(bucketStart.begin(), bucketStart.end() - 1);
    for (const auto& list : perPair)
      for (const CouplingChange& c : list) {
        const auto lower = std::uint32_t(c.key >> 32), higher = std::uint32_t(c.key);
        buckets[cursor[lower]++] = {higher, c.count};
        buckets[cursor[higher]++] = {lower, c.count};
      }
  }
  // Rows stay in the order the pairs filled them (the same for any thread
  // count); a column may repeat across pairs, which the product does not mind.
  cut.rowStart = std::move(bucketStart);
  cut.column.resize(buckets.size());
  cut.count.resize(buckets.size());
  for (std::size_t k = 0; k < buckets.size(); ++k) {
    cut.column[k] = buckets[k].column;
    cut.count[k] = buckets[k].count;
  }
  return cut;
}

} // namespace vlf
