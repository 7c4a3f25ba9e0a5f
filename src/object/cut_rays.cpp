#include "object/cut_rays.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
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

using Link = CutTransport::Link;

// A point on a grid: ray (i, j) at (i, j), and the depth along +w from the
// window plane; and the nearest ray columns and rows on either side of it
// (ceil and floor of q, q first clamped to [-1, n] so that they fit an int and
// say the same about the lattice 0 .. n - 1): a triangle's lattice bounding box
// is then integer minima and maxima of its corners'.
struct Projected {
  glm::dvec2 q;
  double depth;
  glm::ivec2 ceil, floor;
};

// A grid's projection as one affine map, three dot products per point.
class GridProjection {
public:
  explicit GridProjection(const SubfieldGrid& grid)
      : u_(grid.u / grid.spacing()), v_(grid.v / grid.spacing()), w_(grid.w),
        offset_((grid.radius - glm::dot(grid.centre, grid.u)) / grid.spacing() - 0.5,
                (grid.radius - glm::dot(grid.centre, grid.v)) / grid.spacing() - 0.5,
                grid.radius - glm::dot(grid.centre, grid.w)),
        n_(grid.resolution) {}
  Projected operator()(const glm::dvec3& p) const;

private:
  glm::dvec3 u_, v_, w_, offset_;
  int n_;
};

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

Projected GridProjection::operator()(const glm::dvec3& p) const {
  Projected r{{glm::dot(p, u_) + offset_.x, glm::dot(p, v_) + offset_.y}, glm::dot(p, w_) + offset_.z, {}, {}};
  const glm::dvec2 clamped = glm::clamp(r.q, glm::dvec2(-1.0), glm::dvec2(double(n_)));
  r.ceil = {ceilToInt(clamped.x), ceilToInt(clamped.y)};
  r.floor = {floorToInt(clamped.x), floorToInt(clamped.y)};
  return r;
}

double edgeFunction(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// What rasterising needs of an object triangle, gathered once per placement.
struct ObjectTriangle {
  glm::uvec3 corners;
  glm::dvec3 normal;
  std::uint32_t firstCell;
  bool subdivided;
};

// Appends the crossings of the rays of a grid (resolution n, direction w)
// with one triangle of the object, each with the lattice cell it falls in
// (from its barycentric position, as a traced hit would be). `projected` are
// the object's vertices on the grid.
void rasterise(int n, const glm::dvec3& w, const Projected* projected, const ObjectTriangle& triangle,
               std::uint32_t index, const ElementMesh& cells, std::size_t staticSides, std::vector<ObjectHit>& hits) {
  // Most triangles hold one ray centre or none: the lattice bounding box
  // first, in integers.
  const Projected &a = projected[triangle.corners[0]], &b = projected[triangle.corners[1]],
                  &c = projected[triangle.corners[2]];
  const glm::ivec2 first = glm::max(glm::ivec2(0), glm::min(a.ceil, glm::min(b.ceil, c.ceil)));
  const glm::ivec2 last = glm::min(glm::ivec2(n - 1), glm::max(a.floor, glm::max(b.floor, c.floor)));
  if (first.x > last.x || first.y > last.y) return; // between the rays, or off the grid
  const int i0 = first.x, i1 = last.x, j0 = first.y, j1 = last.y;
  std::array<Projected, 3> corner{a, b, c};
  // Barycentric (u, v) of the mesh's corners 1 and 2: swapping the corners to
  // make the projection counter-clockwise swaps them too.
  bool swapped = false;
  double area = edgeFunction(corner[0].q, corner[1].q, corner[2].q);
  if (area == 0.0) return; // edge-on: no ray crosses it
  if (area < 0.0) {
    std::swap(corner[1], corner[2]);
    area = -area;
    swapped = true;
  }
  // The transport's rule: the front faces d when normal . d >= 0.
  const double facing = glm::dot(triangle.normal, w);
  const Side plus = facing >= 0.0 ? Front : Back;
  const Side minus = -facing >= 0.0 ? Front : Back;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const glm::dvec2 p(i, j);
      // Edge k is the one opposite corner k; its function is corner k's weight.
      const double e[3] = {edgeFunction(corner[1].q, corner[2].q, p), edgeFunction(corner[2].q, corner[0].q, p),
                           edgeFunction(corner[0].q, corner[1].q, p)};
      if (e[0] < 0.0 || e[1] < 0.0 || e[2] < 0.0) continue;
      // On an edge (rare): the tie rule decides.
      if ((e[0] == 0.0 && !ownsEdge(corner[1].q, corner[2].q)) || (e[1] == 0.0 && !ownsEdge(corner[2].q, corner[0].q)) ||
          (e[2] == 0.0 && !ownsEdge(corner[0].q, corner[1].q)))
        continue;
      const double depth = (e[0] * corner[0].depth + e[1] * corner[1].depth + e[2] * corner[2].depth) / area;
      std::uint32_t cell = triangle.firstCell;
      if (triangle.subdivided) {
        const double u = (swapped ? e[2] : e[1]) / area, v = (swapped ? e[1] : e[2]) / area;
        cell = cells.elementAt(index, u, v);
      }
      hits.push_back({std::uint32_t(j * n + i), depth, std::uint32_t(staticSides + sideIndex(cell, minus)),
                      std::uint32_t(staticSides + sideIndex(cell, plus))});
    }
}

// A thread's working memory, reused from pair to pair.
struct Scratch {
  std::vector<Projected> projected; // the object's vertices on the pair's grid
  std::vector<ObjectHit> hits, sorted;
  std::vector<std::uint32_t> start;
};

// Orders hits by ray, each ray's by depth: a counting sort over the rays the
// object spans (a few rows of the grid), then the one or two hits of a ray
// by insertion. The result is left in scratch.hits.
void groupByRay(Scratch& scratch) {
  std::vector<ObjectHit>& hits = scratch.hits;
  if (hits.empty()) return;
  std::uint32_t first = hits[0].ray, last = hits[0].ray;
  for (const ObjectHit& h : hits) {
    first = std::min(first, h.ray);
    last = std::max(last, h.ray);
  }
  // start[r] counts the hits before ray first + r; placing a hit moves its
  // ray's start on, so that afterwards start[r] is where ray r + 1 begins.
  std::vector<std::uint32_t>& start = scratch.start;
  start.assign(last - first + 2, 0);
  for (const ObjectHit& h : hits) ++start[h.ray - first + 1];
  for (std::size_t r = 1; r < start.size(); ++r) start[r] += start[r - 1];
  std::vector<ObjectHit>& sorted = scratch.sorted;
  sorted.resize(hits.size());
  for (const ObjectHit& h : hits) sorted[start[h.ray - first]++] = h;
  for (std::size_t r = 0; r + 1 < start.size(); ++r)
    for (std::uint32_t k = (r > 0 ? start[r - 1] : 0) + 1; k < start[r]; ++k)
      for (std::uint32_t m = k; m > (r > 0 ? start[r - 1] : 0) && sorted[m].depth < sorted[m - 1].depth; --m)
        std::swap(sorted[m], sorted[m - 1]);
  hits.swap(sorted);
}

class PairCutter {
public:
  PairCutter(const Scene& scene, const LightField& field, const std::vector<glm::dvec3>& triangleNormals,
             const std::vector<double>& triangleOffsets, bool closedObject)
      : scene_(scene), field_(field), normals_(triangleNormals), offsets_(triangleOffsets),
        closedObject_(closedObject) {}

  // The changes one subfield's rays make when the object crosses them.
  void cut(const Subfield& subfield, Scratch& scratch, Tally& tally, std::vector<Link>& couplings) const {
    groupByRay(scratch);
    const std::vector<ObjectHit>& hits = scratch.hits;
    const RayOrigins rays(subfield.grid);
    Links links;
    for (std::size_t begin = 0; begin < hits.size();) {
      std::size_t end = begin;
      while (end < hits.size() && hits[end].ray == hits[begin].ray) ++end;
      cutRay(subfield, rays, hits.data() + begin, hits.data() + end, tally, links);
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
    std::vector<Link> removed, made;
  };

  static void link(std::uint32_t a, std::uint32_t b, std::int32_t sign, Tally& tally, Links& links) {
    if (a == background && b == background) return;
    if (a == background || b == background) {
      tally.escapes[a == background ? b : a] += sign;
      return;
    }
    const Link link{std::min(a, b), std::max(a, b), sign};
    if (sign > 0) {
      links.made.push_back(link);
    } else if (!links.removed.empty() && links.removed.back().a == link.a && links.removed.back().b == link.b) {
      links.removed.back().count += sign;
    } else {
      links.removed.push_back(link);
    }
  }

  // Ray (i, j) of a grid starts at first + i stepI + j stepJ.
  struct RayOrigins {
    glm::dvec3 first, stepI, stepJ;
    explicit RayOrigins(const SubfieldGrid& grid)
        : first(grid.rayOrigin(0, 0)), stepI(grid.spacing() * grid.u), stepJ(grid.spacing() * grid.v) {}
  };

  void cutRay(const Subfield& subfield, const RayOrigins& rays, const ObjectHit* first, const ObjectHit* last,
              Tally& tally, Links& couplings) const {
    const SubfieldGrid& grid = subfield.grid;
    const std::uint32_t ray = first->ray;
    const auto n = std::uint32_t(grid.resolution);
    const glm::dvec3 origin = rays.first + double(ray % n) * rays.stepI + double(ray / n) * rays.stepJ;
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
        if (!(closedObject_ && insideObject(previous) && insideObject(hit->towardsMinus)))
          link(previous, hit->towardsMinus, +1, tally, couplings);
        previous = hit->towardsPlus;
        ++tally.crossings[(hit->towardsPlus - std::uint32_t(field_.transport->sides())) / 2];
        ++tally.hits;
      }
      link(previous, downstream, +1, tally, couplings);
    }
  }

  // Inside a closed object both ends are back sides, which get no light
  // (DynamicObject::sides) and emit none: the link would carry zero both
  // ways, so it is left out of the products.
  bool insideObject(std::uint32_t side) const {
    const std::uint32_t staticSides = std::uint32_t(field_.transport->sides());
    return side != background && side >= staticSides && (side - staticSides) % 2 == Back;
  }

  const Scene& scene_;
  const LightField& field_;
  const std::vector<glm::dvec3>& normals_;
  const std::vector<double>& offsets_;
  const bool closedObject_;
};

} // namespace

void CutTransport::addProduct(const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& y,
                              ProductBuffers& buffers) const {
  const std::size_t pairs = links.size(), chunks = ProductBuffers::chunks;
  buffers.packOperand(x);
  const std::vector<Packed>& packed = buffers.operand;
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    std::vector<Packed>& buffer = buffers.chunk[c];
    buffer.assign(sides(), Packed{_mm_setzero_ps()});
    for (std::size_t p = c * pairs / chunks; p < (c + 1) * pairs / chunks; ++p)
      for (const Link& link : links[p]) {
        multiplyAdd(buffer[link.a], float(link.count), packed[link.b]);
        if (link.a != link.b) multiplyAdd(buffer[link.b], float(link.count), packed[link.a]);
      }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sides(), 1024), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t r = rows.begin(); r != rows.end(); ++r) y[r] += buffers.chunkSum(r);
  });
}

CutTransport cutTransport(const Scene& scene, const LightField& field, const DynamicObject& object) {
  CutTransport cut;
  const ElementMesh& cells = object.cells();
  cut.staticSides = field.transport->sides();
  cut.objectSides = 2 * cells.size();

  const Scene& mesh = object.mesh();
  std::vector<glm::dvec3> normals(scene.triangleCount());
  std::vector<double> offsets(scene.triangleCount());
  for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
    normals[t] = scene.normal(t);
    offsets[t] = glm::dot(normals[t], scene.vertex(t, 0));
  }
  const PairCutter cutter(scene, field, normals, offsets, object.closed());

  // Pairs in parallel; the tallies are integers, so their sums do not depend
  // on the order, and the coupling lists are merged in pair order.
  tbb::combinable<Tally> tallies([&] {
    return Tally{std::vector<std::int32_t>(cut.sides(), 0), std::vector<std::uint32_t>(cells.size(), 0)};
  });
  cut.links.resize(field.subfields->size());
  std::vector<ObjectTriangle> triangles(mesh.triangleCount());
  for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t)
    triangles[t] = {mesh.triangles[t], object.triangleNormal(t), cells.firstElement(t), cells.subdivision(t) > 1};
  tbb::enumerable_thread_specific<Scratch> scratches;
  const double reach = object.radius();
  tbb::parallel_for(std::size_t(0), field.subfields->size(), [&](std::size_t p) {
    const Subfield& subfield = (*field.subfields)[p];
    const SubfieldGrid& grid = subfield.grid;
    // The object's bounding circle on the grid: nothing outside the window.
    const glm::dvec2 centre = grid.cellPosition(object.centre()) - 0.5;
    const double r = reach / grid.spacing();
    if (centre.x + r < 0.0 || centre.y + r < 0.0 || centre.x - r > grid.resolution - 1 ||
        centre.y - r > grid.resolution - 1)
      return;
    Scratch& scratch = scratches.local();
    const GridProjection project(grid);
    scratch.projected.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) scratch.projected[v] = project(mesh.positions[v]);
    scratch.hits.clear();
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
      rasterise(grid.resolution, grid.w, scratch.projected.data(), triangles[t], t, cells, cut.staticSides,
                scratch.hits);
    cutter.cut(subfield, scratch, tallies.local(), cut.links[p]);
  });

  cut.escapeChange.assign(cut.sides(), 0);
  cut.objectCrossings.assign(cells.size(), 0);
  tallies.combine_each([&](const Tally& t) {
    for (std::size_t x = 0; x < cut.sides(); ++x) cut.escapeChange[x] += t.escapes[x];
    for (std::size_t c = 0; c < cells.size(); ++c) cut.objectCrossings[c] += t.crossings[c];
    cut.cutRays += t.cutRays;
    cut.objectHits += t.hits;
  });

  return cut;
}

} // namespace vlf
