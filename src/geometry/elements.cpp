#include "geometry/elements.h"

#include "geometry/contacts.h"
#include "util/error.h"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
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
// A contact within this fraction of the element size of a triangle's plane
// lies on it (the Cornell emitter hangs 0.5 mm below the ceiling; the default
// element there is 30 mm).
constexpr double contactTolerance = 1.0 / 8.0;
// A part of a cut cell smaller than this fraction of the cell is rounding.
constexpr double emptyPart = 1e-9;
// A contact touches a cell when it comes this close, in lattice units.
constexpr double touching = 1e-7;
// A cluster's triangles face within this angle of its first one's normal,
// which stands for the sides of all of them: a ray's chord under a curved
// cluster, entering and leaving it, has one end on the side that normal does
// not face. Within 3 degrees and the flatness below, no measurable light
// reaches a sphere's inside that way (test_final_gather; 20-degree caps
// without the flatness bound sent 2.5% of a cluster's light there). In radians.
constexpr double clusterAngle = 3.0 * 0.017453292519943295;
// And their corners lie within this fraction of the element size of its
// first one's plane, which stands for where rays cross it.
constexpr double clusterFlatness = 1.0 / 64.0;

double signedArea(const ElementOutline& outline) {
  double twice = 0.0;
  for (int i = 0; i < outline.count; ++i) {
    const glm::dvec2 &p = outline.points[i], &q = outline.points[(i + 1) % outline.count];
    twice += p.x * q.y - p.y * q.x;
  }
  return 0.5 * twice;
}

double lineValue(const glm::dvec3& line, const glm::dvec2& p) { return line.x + line.y * p.x + line.z * p.y; }

// The part of a convex outline where the line's sign is `positive` (Sutherland-Hodgman).
ElementOutline clip(const ElementOutline& outline, const glm::dvec3& line, bool positive) {
  ElementOutline result;
  const double sign = positive ? 1.0 : -1.0;
  for (int i = 0; i < outline.count; ++i) {
    const glm::dvec2 &p = outline.points[i], &q = outline.points[(i + 1) % outline.count];
    const double fp = sign * lineValue(line, p), fq = sign * lineValue(line, q);
    if (fp >= 0.0) result.points[result.count++] = p;
    if ((fp >= 0.0) != (fq >= 0.0)) result.points[result.count++] = p + fp / (fp - fq) * (q - p);
  }
  return result;
}

// The length of segment ab inside a lattice triangle grown by `touching`, in
// lattice units, or a negative number when it misses the cell.
double lengthInside(const std::array<glm::dvec2, 3>& cell, const glm::dvec2& a, const glm::dvec2& b) {
  double t0 = 0.0, t1 = 1.0;
  const glm::dvec2 d = b - a;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 p = cell[k], q = cell[(k + 1) % 3], r = cell[(k + 2) % 3];
    // Inward normal of edge pq, scaled so that it reads lattice units.
    glm::dvec2 n(p.y - q.y, q.x - p.x);
    if (glm::dot(n, r - p) < 0.0) n = -n;
    n /= glm::length(n);
    const double f = glm::dot(n, a - p) + touching, df = glm::dot(n, d);
    if (df == 0.0) {
      if (f < 0.0) return -1.0;
    } else if (df > 0.0) {
      t0 = std::max(t0, -f / df);
    } else {
      t1 = std::min(t1, -f / df);
    }
  }
  return t0 <= t1 ? (t1 - t0) * glm::length(d) : -1.0;
}

struct CellContact {
  std::uint32_t contact;
  double length; // inside the cell, lattice units
};
} // namespace

ElementMesh::ElementMesh(const Scene& scene, double elementSize, ElementUse use, Progress* progress)
    : elementSize_(elementSize) {
  if (!(elementSize > 0.0) || !std::isfinite(elementSize))
    throw ParameterError("elementSize", std::to_string(elementSize) + ": must be a positive length");
  const double targetArea = elementArea(elementSize);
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
  latticeCells_ = parent_.size();
  if (use == ElementUse::Field) {
    cutAlongContacts(scene, progress);
    clusterSmallTriangles(scene, progress);
  }
}

namespace {
// The cells each contact touches, walked row by row of its triangle's
// lattice, with the length of the contact inside each.
std::map<std::uint32_t, std::vector<CellContact>> touchedCells(const ElementMesh& mesh,
                                                               const std::vector<Contact>& contacts) {
  std::map<std::uint32_t, std::vector<CellContact>> touched;
  for (std::uint32_t c = 0; c < contacts.size(); ++c) {
    const Contact& contact = contacts[c];
    const std::uint32_t m = mesh.subdivision(contact.triangle);
    const glm::dvec2 a = contact.fromUV * double(m), b = contact.toUV * double(m);
    const auto row = [&](double y) { return std::clamp(int(std::floor(y)), 0, int(m) - 1); };
    for (int r = row(std::min(a.y, b.y) - touching); r <= row(std::max(a.y, b.y) + touching); ++r) {
      // The segment's x range within the row's band.
      double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
      if (a.y != b.y) {
        const double s0 = std::clamp((r - touching - a.y) / (b.y - a.y), 0.0, 1.0);
        const double s1 = std::clamp((r + 1 + touching - a.y) / (b.y - a.y), 0.0, 1.0);
        x0 = std::min(a.x + s0 * (b.x - a.x), a.x + s1 * (b.x - a.x));
        x1 = std::max(a.x + s0 * (b.x - a.x), a.x + s1 * (b.x - a.x));
      }
      const int last = int(m) - 1 - r;
      for (int col = std::max(0, int(std::floor(x0)) - 1); col <= std::min(last, int(std::floor(x1)) + 1); ++col)
        for (bool down : {false, true}) {
          if (down && col + r + 2 > int(m)) continue;
          const std::uint32_t cell = mesh.firstElement(contact.triangle) + localIndex(m, col, r, down);
          std::array<glm::dvec2, 3> corners = mesh.latticeCorners(cell);
          for (glm::dvec2& p : corners) p *= double(m);
          const double length = lengthInside(corners, a, b);
          if (length >= 0.0) touched[cell].push_back({c, length});
        }
    }
  }
  return touched;
}
} // namespace

void ElementMesh::cutAlongContacts(const Scene& scene, Progress* progress) {
  const std::vector<Contact> contacts = findContacts(scene, contactTolerance * elementSize_, progress);
  cutOf_.assign(latticeCells_, none);
  for (auto& [cell, list] : touchedCells(*this, contacts)) {
    // The longest first; ties (and the order of equal lines) by contact number.
    std::stable_sort(list.begin(), list.end(), [](const CellContact& x, const CellContact& y) { return x.length > y.length; });
    std::vector<const Contact*> longestFirst;
    for (const CellContact& entry : list) longestFirst.push_back(&contacts[entry.contact]);
    Cut cut = linesThrough(scene, cell, longestFirst);
    addParts(cell, cut);
    cutOf_[cell] = std::uint32_t(cuts_.size());
    cuts_.push_back(cut);
  }
  if (parent_.size() >= (1ull << 31))
    throw ParameterError("elementSize", std::to_string(elementSize_) + ": more than 2^31 elements; use a larger size");
  outlineOf_.resize(parent_.size(), none);
}

namespace {
constexpr std::uint32_t noTriangle = std::numeric_limits<std::uint32_t>::max();

// Each candidate's neighbours across the edges that exactly two candidates
// share (by vertex index), noTriangle in the slots left.
std::vector<std::array<std::uint32_t, 3>> edgeNeighbours(const Scene& scene, const std::vector<unsigned char>& candidate) {
  struct EdgeOf {
    std::uint64_t key; // the two vertex indices
    std::uint32_t triangle;
  };
  std::vector<EdgeOf> edges;
  for (std::uint32_t t = 0; t < scene.triangleCount(); ++t) {
    if (!candidate[t]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = scene.triangles[t][k], b = scene.triangles[t][(k + 1) % 3];
      edges.push_back({std::uint64_t(std::min(a, b)) << 32 | std::max(a, b), t});
    }
  }
  tbb::parallel_sort(edges.begin(), edges.end(), [](const EdgeOf& x, const EdgeOf& y) {
    return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
  });
  std::vector<std::array<std::uint32_t, 3>> neighbours(scene.triangleCount(), {noTriangle, noTriangle, noTriangle});
  const auto link = [&](std::uint32_t t, std::uint32_t other) {
    for (std::uint32_t& slot : neighbours[t])
      if (slot == noTriangle) {
        slot = other;
        return;
      }
  };
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    if (j - i == 2 && edges[i].triangle != edges[i + 1].triangle) {
      link(edges[i].triangle, edges[i + 1].triangle);
      link(edges[i + 1].triangle, edges[i].triangle);
    }
    i = j;
  }
  return neighbours;
}
} // namespace

std::vector<std::vector<std::uint32_t>> ElementMesh::growClusters(const Scene& scene, Progress* progress,
                                                                  double& thickness) const {
  const std::size_t n = scene.triangleCount();
  // Whole triangles (m = 1) that no contact cuts.
  std::vector<unsigned char> whole(n, 0);
  for (std::size_t t = 0; t < n; ++t)
    whole[t] = subdivision_[t] == 1 && (cutOf_.empty() || cutOf_[firstElement_[t]] == none);
  const std::vector<std::array<std::uint32_t, 3>> neighbours = edgeNeighbours(scene, whole);
  const std::vector<glm::dvec3> normals = triangleNormals(scene);
  const auto centre = [&](std::uint32_t t) { return (scene.vertex(t, 0) + scene.vertex(t, 1) + scene.vertex(t, 2)) / 3.0; };
  const double target = elementArea(elementSize_), minCosine = std::cos(clusterAngle);
  const auto height = [&](std::uint32_t t, std::uint32_t seed) {
    double most = 0.0;
    for (int k = 0; k < 3; ++k)
      most = std::max(most, std::abs(glm::dot(scene.vertex(t, k) - scene.vertex(seed, 0), normals[seed])));
    return most;
  };
  // Grown in rings (the member list is the queue) from the lowest-numbered
  // triangle not yet taken, so the grouping is the same on every run; within
  // an element size of the seed, so that a cluster stays about an element wide.
  std::vector<unsigned char> taken(n, 0);
  std::vector<std::vector<std::uint32_t>> groups;
  std::vector<std::uint32_t> members;
  constexpr std::size_t progressStep = 4096;
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (progress && (seed + 1) % progressStep == 0) progress->advance(progressStep);
    if (taken[seed] || !whole[seed]) continue;
    taken[seed] = 1;
    members.assign(1, seed);
    double area = scene.area(seed);
    const glm::dvec3 seedCentre = centre(seed);
    for (std::size_t i = 0; i < members.size(); ++i)
      for (const std::uint32_t t : neighbours[members[i]]) {
        if (t == noTriangle || taken[t] || scene.triangleMaterial[t] != scene.triangleMaterial[seed] ||
            glm::dot(normals[t], normals[seed]) < minCosine || area + scene.area(t) > target ||
            glm::distance(centre(t), seedCentre) > elementSize_ || height(t, seed) > clusterFlatness * elementSize_)
          continue;
        taken[t] = 1;
        members.push_back(t);
        area += scene.area(t);
      }
    if (members.size() > 1) {
      for (const std::uint32_t t : members) thickness = std::max(thickness, height(t, seed));
      groups.push_back(members);
    }
  }
  if (progress) progress->advance(n % progressStep);
  return groups;
}

void ElementMesh::renumberClusters(const Scene& scene, const std::vector<std::vector<std::uint32_t>>& groups) {
  // A cluster keeps its first triangle's cell; the other members' cells go,
  // and every element after one moves down by one.
  std::vector<unsigned char> dropped(latticeCells_, 0);
  for (const auto& group : groups)
    for (std::size_t i = 1; i < group.size(); ++i) dropped[firstElement_[group[i]]] = 1;
  std::vector<std::uint32_t> renumbered(parent_.size(), none);
  std::uint32_t next = 0;
  for (std::size_t e = 0; e < parent_.size(); ++e)
    if (e >= latticeCells_ || !dropped[e]) renumbered[e] = next++;
  for (std::size_t e = 0; e < parent_.size(); ++e) {
    if (renumbered[e] == none) continue;
    parent_[renumbered[e]] = parent_[e];
    area_[renumbered[e]] = area_[e];
    if (!outlineOf_.empty()) outlineOf_[renumbered[e]] = outlineOf_[e];
    if (e < latticeCells_ && !cutOf_.empty()) cutOf_[renumbered[e]] = cutOf_[e];
  }
  const std::size_t cells = latticeCells_ - (parent_.size() - next);
  parent_.resize(next);
  area_.resize(next);
  if (!outlineOf_.empty()) outlineOf_.resize(next);
  if (!cutOf_.empty()) cutOf_.resize(cells);
  for (Cut& cut : cuts_)
    for (std::uint32_t& element : cut.elementOf)
      if (element != none) element = renumbered[element];
  for (std::uint32_t& cell : partCell_) cell = renumbered[cell];
  std::vector<std::uint32_t> clusterElement;
  for (const auto& group : groups) clusterElement.push_back(renumbered[firstElement_[group.front()]]);
  for (std::uint32_t& first : firstElement_)
    if (renumbered[first] != none) first = renumbered[first];
  latticeCells_ = cells;

  clusterOf_.assign(parent_.size(), none);
  clusterStart_.assign(1, 0);
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const std::uint32_t e = clusterElement[k];
    clusterOf_[e] = std::uint32_t(k);
    area_[e] = 0.0;
    for (const std::uint32_t t : groups[k]) {
      firstElement_[t] = e;
      area_[e] += scene.area(t);
      clusterTriangles_.push_back(t);
    }
    clusterStart_.push_back(std::uint32_t(clusterTriangles_.size()));
  }
}

void ElementMesh::clusterSmallTriangles(const Scene& scene, Progress* progress) {
  const std::vector<std::vector<std::uint32_t>> groups = growClusters(scene, progress, clusterThickness_);
  if (!groups.empty()) renumberClusters(scene, groups);
}

std::span<const std::uint32_t> ElementMesh::triangles(std::size_t element) const {
  if (!clustered(element)) return {&parent_[element], 1};
  const std::uint32_t k = clusterOf_[element];
  return {clusterTriangles_.data() + clusterStart_[k], clusterTriangles_.data() + clusterStart_[k + 1]};
}

ElementMesh::Cut ElementMesh::linesThrough(const Scene& scene, std::uint32_t cell,
                                           const std::vector<const Contact*>& longestFirst) const {
  Cut cut;
  for (const Contact* contact : longestFirst) {
    if (cut.lineCount == maxCuts) break;
    const glm::dvec2 d = contact->toUV - contact->fromUV;
    const glm::dvec3 line = glm::dvec3(d.y * contact->fromUV.x - d.x * contact->fromUV.y, -d.y, d.x) / glm::length(d);
    // Collinear contacts (a wall cut in strips) make one line.
    bool repeated = false;
    for (int i = 0; i < cut.lineCount; ++i)
      repeated |= glm::length(line - cut.lines[i]) < 1e-9 || glm::length(line + cut.lines[i]) < 1e-9;
    if (repeated) continue;
    const glm::dvec3 normal = glm::normalize(glm::cross(contact->to - contact->from, scene.normal(parent_[cell])));
    cut.planes[cut.lineCount] = {normal, glm::dot(normal, contact->from)};
    cut.lines[cut.lineCount++] = line;
  }
  return cut;
}

void ElementMesh::addParts(std::uint32_t cell, Cut& cut) {
  // One part per sign pattern that holds area.
  ElementOutline whole;
  for (const glm::dvec2& p : latticeCorners(cell)) whole.points[whole.count++] = p;
  const double cellArea = std::abs(signedArea(whole));
  const int patterns = 1 << cut.lineCount;
  std::array<ElementOutline, 1 << maxCuts> parts;
  std::array<double, 1 << maxCuts> partArea{};
  const auto holdsArea = [&](int s) { return partArea[s] > emptyPart * cellArea; };
  int nonEmpty = 0;
  for (int s = 0; s < patterns; ++s) {
    parts[s] = whole;
    for (int i = 0; i < cut.lineCount && parts[s].count > 0; ++i) parts[s] = clip(parts[s], cut.lines[i], (s >> i) & 1);
    partArea[s] = parts[s].count >= 3 ? std::abs(signedArea(parts[s])) : 0.0;
    if (holdsArea(s)) ++nonEmpty;
  }
  cut.elementOf.fill(none);
  const double wholeArea = area_[cell];
  bool first = true;
  for (int s = 0; s < patterns; ++s) {
    if (!holdsArea(s)) continue;
    std::uint32_t element = cell;
    if (!first) {
      element = std::uint32_t(parent_.size());
      parent_.push_back(parent_[cell]);
      area_.push_back(0.0);
      partCell_.push_back(cell);
    }
    first = false;
    cut.elementOf[s] = element;
    area_[element] = wholeArea * partArea[s] / cellArea;
    if (nonEmpty > 1) {
      if (outlineOf_.size() < parent_.size()) outlineOf_.resize(parent_.size(), none);
      outlineOf_[element] = std::uint32_t(outlines_.size());
      outlines_.push_back(parts[s]);
    }
  }
  // A point on a line may read a pattern with no area: give it the part
  // that differs from it in the fewest lines (the larger on a tie).
  for (int s = 0; s < patterns; ++s) {
    if (cut.elementOf[s] != none) continue;
    int best = -1;
    for (int q = 0; q < patterns; ++q) {
      if (!holdsArea(q)) continue;
      const int differ = std::popcount(unsigned(q ^ s)), bestDiffer = best < 0 ? 99 : std::popcount(unsigned(best ^ s));
      if (differ < bestDiffer || (differ == bestDiffer && partArea[q] > partArea[best])) best = q;
    }
    cut.elementOf[s] = cut.elementOf[best];
  }
}

std::uint32_t ElementMesh::signature(const Cut& cut, double u, double v) const {
  std::uint32_t s = 0;
  for (int i = 0; i < cut.lineCount; ++i)
    if (lineValue(cut.lines[i], {u, v}) >= 0.0) s |= 1u << i;
  return s;
}

std::uint32_t ElementMesh::elementAt(std::size_t triangle, double u, double v) const {
  const std::uint32_t m = subdivision_[triangle];
  const double x = std::clamp(u, 0.0, 1.0) * m, y = std::clamp(v, 0.0, 1.0) * m;
  // x, y >= 0: truncation is the floor, without a call into libm (this runs
  // per traced crossing and per object hit).
  const auto b = std::min(std::uint32_t(y), m - 1);
  const auto a = std::min(std::uint32_t(x), m - 1 - b);
  const bool down = (x - a) + (y - b) > 1.0 && a + b + 2 <= m;
  const std::uint32_t cell = firstElement_[triangle] + localIndex(m, a, b, down);
  if (cutOf_.empty() || cutOf_[cell] == none) return cell;
  const Cut& cut = cuts_[cutOf_[cell]];
  return cut.elementOf[signature(cut, u, v)];
}

std::uint32_t ElementMesh::cell(std::size_t element) const {
  return element < latticeCells_ ? std::uint32_t(element) : partCell_[element - latticeCells_];
}

std::array<glm::dvec2, 3> ElementMesh::latticeCorners(std::size_t element) const {
  const std::uint32_t c = cell(element);
  const std::uint32_t t = parent_[c];
  const std::uint32_t m = subdivision_[t];
  const std::uint32_t local = c - firstElement_[t];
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

ElementOutline ElementMesh::outline(std::size_t element) const {
  if (!outlineOf_.empty() && outlineOf_[element] != none) return outlines_[outlineOf_[element]];
  ElementOutline result;
  for (const glm::dvec2& p : latticeCorners(element)) result.points[result.count++] = p;
  return result;
}

std::vector<glm::dvec3> ElementMesh::corners(const Scene& scene, std::size_t element) const {
  if (clustered(element)) {
    std::vector<glm::dvec3> result;
    for (const std::uint32_t t : triangles(element))
      for (int k = 0; k < 3; ++k) result.push_back(scene.vertex(t, k));
    return result;
  }
  const ElementOutline o = outline(element);
  const std::uint32_t t = parent_[element];
  const glm::dvec3 p0 = scene.vertex(t, 0), e1 = scene.vertex(t, 1) - p0, e2 = scene.vertex(t, 2) - p0;
  std::vector<glm::dvec3> result;
  for (int i = 0; i < o.count; ++i) result.push_back(p0 + o.points[i].x * e1 + o.points[i].y * e2);
  return result;
}

glm::dvec3 ElementMesh::centroid(const Scene& scene, std::size_t element) const {
  if (clustered(element)) {
    glm::dvec3 sum(0.0);
    for (const std::uint32_t t : triangles(element))
      sum += scene.area(t) * (scene.vertex(t, 0) + scene.vertex(t, 1) + scene.vertex(t, 2)) / 3.0;
    return sum / area_[element];
  }
  const std::uint32_t t = parent_[element];
  const glm::dvec3 p0 = scene.vertex(t, 0), e1 = scene.vertex(t, 1) - p0, e2 = scene.vertex(t, 2) - p0;
  const glm::dvec2 uv = centroidUV(element);
  return p0 + uv.x * e1 + uv.y * e2;
}

glm::dvec2 ElementMesh::centroidUV(std::size_t element) const {
  const ElementOutline o = outline(element);
  glm::dvec2 sum(0.0);
  if (o.count == 3) {
    sum = (o.points[0] + o.points[1] + o.points[2]) / 3.0;
  } else {
    // Fan triangles' centroids weighted by their areas.
    double weight = 0.0;
    for (int i = 1; i + 1 < o.count; ++i) {
      const glm::dvec2 d1 = o.points[i] - o.points[0], d2 = o.points[i + 1] - o.points[0];
      const double a = std::abs(d1.x * d2.y - d1.y * d2.x);
      sum += a * (o.points[0] + o.points[i] + o.points[i + 1]) / 3.0;
      weight += a;
    }
    sum /= weight;
  }
  return sum;
}

std::array<QuadraturePoint, 4> ElementMesh::quadrature(const Scene& scene, std::size_t element) const {
  std::array<QuadraturePoint, 4> result;
  if (clustered(element)) {
    const std::span<const std::uint32_t> members = triangles(element);
    std::size_t i = 0;
    double below = 0.0; // the area of the members before member i
    for (int k = 0; k < 4; ++k) {
      const double middle = (k + 0.5) / 4.0 * area_[element];
      while (i + 1 < members.size() && below + scene.area(members[i]) < middle) below += scene.area(members[i++]);
      const std::uint32_t t = members[i];
      result[k] = {(scene.vertex(t, 0) + scene.vertex(t, 1) + scene.vertex(t, 2)) / 3.0, scene.normal(t), 0.25};
    }
    return result;
  }
  const ElementOutline o = outline(element);
  const std::uint32_t t = parent_[element];
  const glm::dvec3 p0 = scene.vertex(t, 0), e1 = scene.vertex(t, 1) - p0, e2 = scene.vertex(t, 2) - p0;
  const glm::dvec3 n = scene.normal(t);
  const auto at = [&](const glm::dvec2& uv) { return p0 + uv.x * e1 + uv.y * e2; };
  if (o.count == 3) {
    const glm::dvec3 c[3] = {at(o.points[0]), at(o.points[1]), at(o.points[2])};
    result = {{{(4.0 * c[0] + c[1] + c[2]) / 6.0, n, 0.25},
               {(c[0] + 4.0 * c[1] + c[2]) / 6.0, n, 0.25},
               {(c[0] + c[1] + 4.0 * c[2]) / 6.0, n, 0.25},
               {(c[0] + c[1] + c[2]) / 3.0, n, 0.25}}};
    return result;
  }
  // The fan, then the largest piece halved through its longest edge until
  // there are four (a cut cell has at most 3 + maxCuts = 6 corners).
  struct Piece {
    std::array<glm::dvec2, 3> p;
    double area;
  };
  const auto piece = [](const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    const glm::dvec2 d1 = b - a, d2 = c - a;
    return Piece{{a, b, c}, 0.5 * std::abs(d1.x * d2.y - d1.y * d2.x)};
  };
  std::vector<Piece> pieces;
  for (int i = 1; i + 1 < o.count; ++i) pieces.push_back(piece(o.points[0], o.points[i], o.points[i + 1]));
  // Ties (halves of one piece) go to the first, beyond rounding, so that the
  // choice does not depend on the scene's scale or position.
  const auto clearlyMore = [](double a, double b) { return a > b * (1.0 + 1e-9); };
  while (pieces.size() < 4) {
    auto largest = pieces.begin();
    for (auto p = pieces.begin(); p != pieces.end(); ++p)
      if (clearlyMore(p->area, largest->area)) largest = p;
    const Piece split = *largest;
    int longest = 0; // the edge from corner k to k + 1
    for (int k = 1; k < 3; ++k)
      if (clearlyMore(glm::distance(split.p[k], split.p[(k + 1) % 3]),
                      glm::distance(split.p[longest], split.p[(longest + 1) % 3])))
        longest = k;
    const glm::dvec2 &a = split.p[longest], &b = split.p[(longest + 1) % 3], &c = split.p[(longest + 2) % 3];
    const glm::dvec2 middle = 0.5 * (a + b);
    *largest = piece(a, middle, c);
    pieces.push_back(piece(middle, b, c));
  }
  double total = 0.0;
  for (const Piece& p : pieces) total += p.area;
  for (int k = 0; k < 4; ++k)
    result[k] = {at((pieces[k].p[0] + pieces[k].p[1] + pieces[k].p[2]) / 3.0), n, pieces[k].area / total};
  return result;
}

std::vector<ContactPlane> ElementMesh::contactsOf(std::size_t cell) const {
  if (cutOf_.empty() || cell >= latticeCells_ || cutOf_[cell] == none) return {};
  const Cut& cut = cuts_[cutOf_[cell]];
  return {cut.planes.begin(), cut.planes.begin() + cut.lineCount};
}

} // namespace vlf
