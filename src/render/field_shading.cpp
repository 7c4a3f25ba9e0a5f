#include "render/field_shading.h"

#include "util/error.h"
#include "field/gather.h"
#include "field/transport.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace vlf {

namespace {

// Lattice vertices closer than this (relative to the scene's radius) are one.
constexpr double weldTolerance = 1e-6;
// Normals of triangles whose shared vertices are welded agree this closely.
constexpr double weldCosine = 0.999;
constexpr std::uint32_t noPart = std::numeric_limits<std::uint32_t>::max();
// A gradient is fitted only where the centroids span the plane: det(M) above
// this times trace(M)^2 (1/4 for centroids spread evenly in every direction).
constexpr double gradientConditioning = 1e-3;
// A ring whose centroid is this close to its vertex (in element sizes) is
// centred on it: the gradient would move nothing, so it costs no terms.
constexpr double centredTolerance = 1e-9;
// Lookup: a ray's crossing belongs to the shaded surface if its depth is this
// close to the point's, in ray spacings.
constexpr double lookupDepthTolerance = 1.5;

// Merges coinciding lattice vertices of triangles with the same material and
// normal. Positions are relative to the scene's centre (so cell indices stay
// small); a match lies within `tolerance`, so in one of the at most 8 cells
// that the box position +- tolerance touches.
class VertexWelder {
public:
  explicit VertexWelder(double tolerance) : tolerance_(tolerance), cellSize_(4.0 * tolerance) {}

  std::uint32_t weld(const glm::dvec3& position, const glm::dvec3& normal, std::uint32_t material) {
    const glm::i64vec3 lo = cellOf(position - tolerance_), hi = cellOf(position + tolerance_);
    for (std::int64_t x = lo.x; x <= hi.x; ++x)
      for (std::int64_t y = lo.y; y <= hi.y; ++y)
        for (std::int64_t z = lo.z; z <= hi.z; ++z) {
          const auto found = head_.find(key({x, y, z}));
          if (found == head_.end()) continue;
          for (std::uint32_t i = found->second; i != none; i = vertices_[i].next) {
            const Vertex& v = vertices_[i];
            if (v.material == material && glm::dot(v.normal, normal) > weldCosine &&
                glm::length(v.position - position) <= tolerance_)
              return i;
          }
        }
    const auto id = std::uint32_t(vertices_.size());
    auto [slot, inserted] = head_.try_emplace(key(cellOf(position)), id);
    vertices_.push_back({position, normal, material, inserted ? none : slot->second});
    slot->second = id;
    return id;
  }
  std::size_t size() const { return vertices_.size(); }

private:
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  struct Vertex {
    glm::dvec3 position, normal;
    std::uint32_t material, next; // next: the previous vertex added to the same key
  };
  glm::i64vec3 cellOf(const glm::dvec3& p) const { return glm::i64vec3(glm::floor(p / cellSize_)); }
  // Distinct cells may share a key; the distance test keeps them apart.
  static std::uint64_t key(const glm::i64vec3& c) {
    return std::uint64_t(c.x) * 0x9e3779b97f4a7c15ull ^ std::uint64_t(c.y) * 0xc2b2ae3d27d4eb4full ^
           std::uint64_t(c.z) * 0x165667b19e3779f9ull;
  }

  double tolerance_, cellSize_;
  std::unordered_map<std::uint64_t, std::uint32_t> head_;
  std::vector<Vertex> vertices_;
};

// Index of lattice vertex (a, b), a + b <= m, of a triangle cut m x m: row b
// holds m + 1 - b vertices.
std::uint64_t latticeVertexIndex(std::uint64_t m, std::uint64_t a, std::uint64_t b) {
  return b * (m + 1) - b * (b - 1) / 2 + a;
}

} // namespace

FieldShading::FieldShading(const Scene& scene, const LightField& field, bool quiet)
    : scene_(scene), field_(field), light_(scene) {
  const std::size_t sides = 2 * field.elements.size();
  if (field.sceneHash != scene.hash())
    throw InputError("the light field was built for another scene");
  if (field.solution.radiance.size() != sides || field.solution.irradiance.size() != sides ||
      field.solution.directIrradiance.size() != sides)
    throw InputError("the light field holds no complete solution (radiance, irradiance and direct irradiance per side)");
  normals_ = triangleNormals(scene);
  Progress progress("preparing the shading (3 passes)", 3 * field.elements.size(), "elements", quiet);
  computeVertexValues(progress);
}

void FieldShading::computeVertexValues(Progress& progress) {
  const ElementMesh& mesh = field_.elements;
  const Radiosity& solution = field_.solution;
  const Bounds bounds = scene_.bounds();

  // Every lattice vertex of every triangle, welded.
  std::vector<std::uint64_t> firstVertex(scene_.triangleCount() + 1, 0);
  for (std::size_t t = 0; t < scene_.triangleCount(); ++t) {
    const std::uint64_t m = mesh.subdivision(t);
    firstVertex[t + 1] = firstVertex[t] + (m + 1) * (m + 2) / 2;
  }
  std::vector<std::uint32_t> welded(firstVertex.back());
  VertexWelder welder(weldTolerance * bounds.radius());
  for (std::size_t t = 0; t < scene_.triangleCount(); ++t) {
    const std::uint32_t m = mesh.subdivision(t);
    const glm::dvec3 p0 = scene_.vertex(t, 0) - bounds.centre();
    const glm::dvec3 e1 = scene_.vertex(t, 1) - scene_.vertex(t, 0), e2 = scene_.vertex(t, 2) - scene_.vertex(t, 0);
    for (std::uint32_t b = 0; b <= m; ++b)
      for (std::uint32_t a = 0; a + b <= m; ++a)
        welded[firstVertex[t] + latticeVertexIndex(m, a, b)] =
            welder.weld(p0 + (double(a) / m) * e1 + (double(b) / m) * e2, normals_[t], scene_.triangleMaterial[t]);
    progress.advance(std::size_t(m) * m);
  }

  // Each piece's corners as welded vertices (a cut cell's parts share
  // the cell's corners), then split along contacts, then the area around each.
  numberPieces();
  pieceVertices_.resize(pieceCount());
  for (std::uint32_t p = 0; p < pieceCount(); ++p) {
    const std::uint32_t t = pieceTriangle(p), m = mesh.subdivision(t);
    const auto corners = mesh.latticeCorners(pieceElement(p));
    for (int c = 0; c < 3; ++c) {
      const auto a = std::uint64_t(std::lround(corners[c].x * m)), b = std::uint64_t(std::lround(corners[c].y * m));
      pieceVertices_[p][c] = welded[firstVertex[t] + latticeVertexIndex(m, a, b)];
    }
  }
  progress.advance(mesh.size() - mesh.latticeCells()); // the parts of cut cells
  const std::size_t vertexCount = splitVerticesAtContacts(welder.size());
  partOf_.assign(mesh.size(), noPart);
  for (std::uint32_t e = 0; e < mesh.size(); ++e)
    if (!mesh.contactsOf(mesh.cell(e)).empty()) {
      partOf_[e] = std::uint32_t(partCentroids_.size());
      partCentroids_.push_back({e, cellWeights(e, mesh.centroidUV(e))});
    }
  reconstructionTerms(vertexCount, progress);
  std::vector<glm::dvec3> indirect(solution.irradiance.size());
  for (std::size_t x = 0; x < indirect.size(); ++x) indirect[x] = solution.irradiance[x] - solution.directIrradiance[x];
  radiance_ = smoothed(solution.radiance);
  progress.advance(mesh.size() / 2);
  indirectIrradiance_ = smoothed(indirect);
  progress.advance(mesh.size() - mesh.size() / 2);
  progress.finish();
}

std::size_t FieldShading::splitVerticesAtContacts(std::size_t vertexCount) {
  const ElementMesh& mesh = field_.elements;
  const double offsetTolerance = 1e-9 * scene_.bounds().radius();
  // The contact planes through the cells around each vertex, each once.
  std::unordered_map<std::uint32_t, std::vector<ContactPlane>> planesAt;
  for (std::uint32_t e = 0; e < mesh.size(); ++e) {
    const std::vector<ContactPlane> planes = mesh.contactsOf(mesh.cell(e));
    if (planes.empty()) continue;
    for (int c = 0; c < 3; ++c) {
      std::vector<ContactPlane>& list = planesAt[pieceVertices_[e][c]];
      for (const ContactPlane& plane : planes) {
        const bool known = std::any_of(list.begin(), list.end(), [&](const ContactPlane& p) {
          return (glm::length(p.normal - plane.normal) < 1e-9 && std::abs(p.offset - plane.offset) < offsetTolerance) ||
                 (glm::length(p.normal + plane.normal) < 1e-9 && std::abs(p.offset + plane.offset) < offsetTolerance);
        });
        if (!known && list.size() < 32) list.push_back(plane);
      }
    }
  }
  if (planesAt.empty()) return vertexCount;
  // Around such a vertex the elements on different sides of a contact get
  // vertices of their own: one per pattern of sides, read at each element's
  // centroid, so that no value is averaged across a contact. In piece
  // order, so the numbering is deterministic.
  std::unordered_map<std::uint32_t, std::vector<std::pair<std::uint32_t, std::uint32_t>>> sidesAt; // pattern -> vertex
  for (std::uint32_t p = 0; p < pieceCount(); ++p) {
    glm::dvec3 centroid(0.0);
    bool known = false;
    for (int c = 0; c < 3; ++c) {
      const auto found = planesAt.find(pieceVertices_[p][c]);
      if (found == planesAt.end()) continue;
      if (!known) centroid = pieceCentroid(p);
      known = true;
      std::uint32_t pattern = 0;
      for (std::size_t i = 0; i < found->second.size(); ++i)
        if (found->second[i].side(centroid) > 0.0) pattern |= 1u << i;
      auto& seen = sidesAt[found->first];
      const auto same = std::find_if(seen.begin(), seen.end(), [&](const auto& p) { return p.first == pattern; });
      if (same != seen.end()) {
        pieceVertices_[p][c] = same->second;
      } else {
        const auto vertex = seen.empty() ? found->first : std::uint32_t(vertexCount++);
        seen.emplace_back(pattern, vertex);
        pieceVertices_[p][c] = vertex;
      }
    }
  }
  return vertexCount;
}

std::array<double, 3> FieldShading::cellWeights(std::uint32_t element, const glm::dvec2& uv) const {
  // Barycentric coordinates of (u, v) in the element's lattice triangle.
  const auto c = field_.elements.latticeCorners(element);
  const glm::dvec2 d1 = c[1] - c[0], d2 = c[2] - c[0], p = uv - c[0];
  const double det = d1.x * d2.y - d1.y * d2.x;
  const double w1 = (p.x * d2.y - p.y * d2.x) / det, w2 = (d1.x * p.y - d1.y * p.x) / det;
  // A float hit may fall a hair outside its element: clamp onto it.
  std::array<double, 3> w{std::max(0.0, 1.0 - w1 - w2), std::max(0.0, w1), std::max(0.0, w2)};
  const double sum = w[0] + w[1] + w[2];
  for (double& x : w) x /= sum;
  return w;
}

FieldShading::Interpolation FieldShading::interpolation(const SurfacePoint& point) const {
  const std::uint32_t element = field_.elements.elementAt(point.triangle, point.u, point.v);
  return {element, cellWeights(element, {point.u, point.v})};
}

glm::dvec3 FieldShading::smoothRadiance(const SurfacePoint& point, Side side) const {
  return interpolate(radiance_, point, side);
}

glm::dvec3 FieldShading::smoothIndirectIrradiance(const SurfacePoint& point, Side side) const {
  // The solver's residual can leave the difference of the two a hair below zero.
  return glm::max(interpolate(indirectIrradiance_, point, side), glm::dvec3(0.0));
}

FieldShading::VertexRings FieldShading::vertexRings(std::size_t vertexCount) const {
  const ElementMesh& mesh = field_.elements;
  VertexRings rings;
  rings.start.assign(vertexCount + 1, 0);
  rings.ring.resize(3 * pieceCount());
  for (const auto& corners : pieceVertices_)
    for (const std::uint32_t v : corners) ++rings.start[v + 1];
  for (std::size_t v = 0; v < vertexCount; ++v) rings.start[v + 1] += rings.start[v];
  std::vector<std::uint32_t> filled(rings.start.begin(), rings.start.end() - 1);
  rings.centroid.resize(pieceCount());
  rings.area.resize(pieceCount());
  rings.position.resize(vertexCount);
  for (std::uint32_t p = 0; p < pieceCount(); ++p) {
    rings.centroid[p] = pieceCentroid(p);
    const std::uint32_t e = pieceElement(p), t = pieceTriangle(p);
    rings.area[p] = mesh.areaIn(scene_, e, t);
    const glm::dvec3 p0 = scene_.vertex(t, 0), e1 = scene_.vertex(t, 1) - p0, e2 = scene_.vertex(t, 2) - p0;
    const auto corners = mesh.latticeCorners(e);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = pieceVertices_[p][c];
      rings.ring[filled[v]++] = p;
      rings.position[v] = p0 + corners[c].x * e1 + corners[c].y * e2;
    }
  }
  return rings;
}

void FieldShading::numberPieces() {
  const ElementMesh& mesh = field_.elements;
  if (mesh.clusters() == 0) return;
  extraPieceOf_.assign(scene_.triangleCount(), noPart);
  for (std::uint32_t e = 0; e < mesh.size(); ++e) {
    const std::span<const std::uint32_t> members = mesh.triangles(e);
    for (std::size_t i = 1; i < members.size(); ++i) {
      extraPieceOf_[members[i]] = std::uint32_t(mesh.size() + extraElement_.size());
      extraElement_.push_back(e);
      extraTriangle_.push_back(members[i]);
    }
  }
}

std::uint32_t FieldShading::pieceAt(std::uint32_t triangle, std::uint32_t element) const {
  return extraPieceOf_.empty() || extraPieceOf_[triangle] == noPart ? element : extraPieceOf_[triangle];
}

glm::dvec3 FieldShading::pieceCentroid(std::uint32_t piece) const {
  const std::uint32_t e = pieceElement(piece);
  if (!field_.elements.clustered(e)) return field_.elements.centroid(scene_, e);
  const std::uint32_t t = pieceTriangle(piece);
  return (scene_.vertex(t, 0) + scene_.vertex(t, 1) + scene_.vertex(t, 2)) / 3.0;
}

// A vertex on a surface's edge or on a contact has its elements on one side:
// their mean is the light a little inside, too flat where the light falls
// towards the edge (the floor at a block's foot, a room's corners). So the
// mean is moved to the vertex along the gradient fitted, by area-weighted
// least squares, to the elements around the ring's vertices (on the same
// side of every contact, since split vertices are not shared). Inside a
// surface the ring's centroid is the vertex and nothing moves.
void FieldShading::vertexTerms(std::uint32_t v, const VertexRings& rings, std::vector<Term>& terms,
                               std::vector<std::uint32_t>& wide) const {
  const ElementMesh& mesh = field_.elements;
  terms.clear();
  wide.clear();
  double area = 0.0;
  glm::dvec3 mean(0.0);
  for (const std::uint32_t p : rings.around(v)) {
    area += rings.area[p];
    mean += rings.area[p] * rings.centroid[p];
  }
  if (area > 0.0) {
    mean /= area;
    for (const std::uint32_t p : rings.around(v)) terms.push_back({pieceElement(p), rings.area[p] / area});
    // Inside a surface the ring's centroid is the vertex, up to rounding.
    if (glm::length(rings.position[v] - mean) > centredTolerance * mesh.elementSize()) {
      for (const std::uint32_t p : rings.around(v))
        for (const std::uint32_t w : pieceVertices_[p])
          for (const std::uint32_t f : rings.around(w)) wide.push_back(f);
      std::sort(wide.begin(), wide.end());
      wide.erase(std::unique(wide.begin(), wide.end()), wide.end());
      addGradientTerms(wide, rings, rings.position[v] - mean, terms);
    }
  }
  std::sort(terms.begin(), terms.end(), [](const Term& x, const Term& y) { return x.element < y.element; });
}

void FieldShading::reconstructionTerms(std::size_t vertexCount, Progress& progress) {
  const VertexRings rings = vertexRings(vertexCount);
  // In blocks of vertices in parallel, each block's terms then joined in
  // vertex order: the same terms for any thread count.
  constexpr std::uint32_t block = 4096;
  const std::uint32_t blocks = std::uint32_t((vertexCount + block - 1) / block);
  std::vector<std::vector<Term>> blockTerms(blocks);
  termStart_.assign(vertexCount + 1, 0);
  tbb::parallel_for(std::uint32_t(0), blocks, [&](std::uint32_t b) {
    std::vector<Term>& out = blockTerms[b];
    std::vector<Term> terms;
    std::vector<std::uint32_t> wide;
    const auto last = std::uint32_t(std::min<std::size_t>(vertexCount, std::size_t(b + 1) * block));
    for (std::uint32_t v = b * block; v < last; ++v) {
      vertexTerms(v, rings, terms, wide);
      const std::size_t first = out.size();
      for (const Term& term : terms) { // the terms of one element summed
        if (out.size() > first && out.back().element == term.element)
          out.back().weight += term.weight;
        else
          out.push_back(term);
      }
      termStart_[v + 1] = std::uint32_t(out.size() - first); // a count until joined
    }
    // The block's share of one pass over the elements; the shares sum to it.
    const auto share = [&](std::size_t vertex) { return field_.elements.size() * vertex / vertexCount; };
    progress.advance(share(last) - share(std::size_t(b) * block));
  });
  std::size_t total = 0;
  for (const std::vector<Term>& part : blockTerms) total += part.size();
  terms_.clear();
  terms_.reserve(total);
  for (std::vector<Term>& part : blockTerms) {
    terms_.insert(terms_.end(), part.begin(), part.end());
    part = {}; // freed as it goes: a million triangles make 16 M terms
  }
  for (std::size_t v = 0; v < vertexCount; ++v) termStart_[v + 1] += termStart_[v];
}

void FieldShading::addGradientTerms(std::span<const std::uint32_t> pieces, const VertexRings& rings,
                                    const glm::dvec3& offset, std::vector<Term>& terms) const {
  const std::vector<glm::dvec3>& centroid = rings.centroid;
  const glm::dvec3 normal = normals_[pieceTriangle(pieces.front())];
  const glm::dvec3 t1 = glm::normalize(std::abs(normal.x) < 0.9 ? glm::cross(normal, glm::dvec3(1, 0, 0))
                                                                : glm::cross(normal, glm::dvec3(0, 1, 0)));
  const glm::dvec3 t2 = glm::cross(normal, t1);
  double area = 0.0;
  glm::dvec3 mean(0.0);
  for (const std::uint32_t p : pieces) {
    area += rings.area[p];
    mean += rings.area[p] * centroid[p];
  }
  mean /= area;
  const auto tangent = [&](const glm::dvec3& d) { return glm::dvec2(glm::dot(d, t1), glm::dot(d, t2)); };
  // Normal equations of f(x) = a + g . (x - mean): M g = sum A_e d_e f_e.
  double m00 = 0.0, m01 = 0.0, m11 = 0.0;
  for (const std::uint32_t p : pieces) {
    const glm::dvec2 d = tangent(centroid[p] - mean);
    m00 += rings.area[p] * d.x * d.x;
    m01 += rings.area[p] * d.x * d.y;
    m11 += rings.area[p] * d.y * d.y;
  }
  const double det = m00 * m11 - m01 * m01, trace = m00 + m11;
  if (!(det > gradientConditioning * trace * trace)) return; // the centroids (nearly) on a line: no gradient
  // The value at the vertex moves by g . offset = sum A_e (d_e . M^-1 offset) f_e.
  const glm::dvec2 o = tangent(offset);
  const glm::dvec2 q{(m11 * o.x - m01 * o.y) / det, (m00 * o.y - m01 * o.x) / det};
  for (const std::uint32_t p : pieces)
    terms.push_back({pieceElement(p), rings.area[p] * glm::dot(tangent(centroid[p] - mean), q)});
}

FieldShading::VertexField FieldShading::smoothed(const std::vector<glm::dvec3>& perSide) const {
  const ElementMesh& mesh = field_.elements;
  if (perSide.size() != 2 * mesh.size()) throw std::invalid_argument("FieldShading::smoothed: not one value per element side");
  VertexField field;
  field.values.resize(termStart_.size() - 1);
  for (std::size_t v = 0; v + 1 < termStart_.size(); ++v)
    for (Side side : {Front, Back}) {
      glm::dvec3 sum(0.0), lowest(INFINITY), highest(-INFINITY);
      for (std::uint32_t i = termStart_[v]; i < termStart_[v + 1]; ++i) {
        const glm::dvec3& value = perSide[sideIndex(terms_[i].element, side)];
        sum += terms_[i].weight * value;
        lowest = glm::min(lowest, value);
        highest = glm::max(highest, value);
      }
      // A steep or noisy fit may reach at most the range of the values it
      // read beyond them (a linear function's extrapolation to a corner
      // takes up to about half of it).
      if (termStart_[v + 1] > termStart_[v])
        sum = glm::clamp(sum, 2.0 * lowest - highest, 2.0 * highest - lowest);
      field.values[v][side] = glm::vec3(sum);
    }
  // The interpolation is linear over a part, so its mean is its value at the
  // part's centroid.
  field.partOffsets.resize(partCentroids_.size());
  for (std::size_t i = 0; i < partCentroids_.size(); ++i) {
    const PartCentroid& part = partCentroids_[i];
    auto& offsets = field.partOffsets[i];
    for (Side side : {Front, Back}) {
      glm::dvec3 atCentroid(0.0);
      for (int c = 0; c < 3; ++c)
        atCentroid += part.weights[c] * glm::dvec3(field.values[pieceVertices_[part.element][c]][side]);
      offsets[side] = glm::vec3(perSide[sideIndex(part.element, side)] - atCentroid);
    }
  }
  return field;
}

glm::dvec3 FieldShading::interpolate(const VertexField& field, const SurfacePoint& point, Side side) const {
  const Interpolation in = interpolation(point);
  glm::dvec3 value(0.0);
  const std::uint32_t piece = pieceAt(point.triangle, in.element);
  for (int c = 0; c < 3; ++c) value += in.weights[c] * glm::dvec3(field.values[pieceVertices_[piece][c]][side]);
  if (const std::uint32_t part = partOf_[in.element]; part != noPart) value += glm::dvec3(field.partOffsets[part][side]);
  return value;
}

glm::dvec3 FieldShading::lookupRadiance(const SurfacePoint& point, const glm::dvec3& toEye) const {
  const ElementMesh& mesh = field_.elements;
  glm::dvec3 sum(0.0);
  double weightSum = 0.0;
  for (const DirectionSet::Weight& direction : field_.directions.interpolation(toEye)) {
    if (direction.weight <= 0.0) continue;
    const Subfield& subfield = (*field_.subfields)[field_.directions.pairOf(direction.index)];
    const SubfieldGrid& grid = subfield.grid;
    // Depth along +w from the window plane, the same for every ray of the grid.
    const double depth = glm::dot(point.position - grid.centre, grid.w) + grid.radius;
    const double tolerance = lookupDepthTolerance * grid.spacing();
    // Bilinear over the four rays around the point.
    for (const SubfieldGrid::RayAround& around : grid.raysAround(point.position)) {
      const double weight = direction.weight * around.weight;
      if (weight <= 0.0) continue;
      const std::size_t ray = around.ray;
      // The crossing nearest the point's depth; crossings are sorted along +w.
      double nearest = tolerance;
      std::int64_t found = -1;
      for (std::uint32_t k = subfield.rayStart[ray]; k < subfield.rayStart[ray + 1]; ++k) {
        const std::uint32_t element = subfield.crossings[k];
        const double offset = crossingDepth(scene_, mesh, grid, ray, element, normals_[mesh.parent(element)]) - depth;
        if (std::abs(offset) <= nearest) {
          nearest = std::abs(offset);
          found = k;
        }
        if (offset > nearest) break;
      }
      if (found < 0) continue; // the ray misses this surface: leave it out
      const std::uint32_t element = subfield.crossings[std::size_t(found)];
      sum += weight * field_.radiance(element, sideFacing(scene_, mesh, element, toEye));
      weightSum += weight;
    }
  }
  if (weightSum > 0.0) return sum / weightSum;
  // No ray near the point in any of the directions (grazing views of small
  // surfaces): the point's own element.
  const std::uint32_t element = mesh.elementAt(point.triangle, point.u, point.v);
  return field_.radiance(element, sideFacing(scene_, mesh, element, toEye));
}

glm::dvec3 FieldShading::radiance(const EmbreeScene& occluders, const SurfacePoint& point, const glm::dvec3& toEye,
                                  const ShadingSettings& settings, SampleRandom& random) const {
  const glm::dvec3& normal = normals_[point.triangle];
  const Side side = glm::dot(normal, toEye) >= 0.0 ? Front : Back;
  random.visibility = Visibility::Unlit; // unless shadow rays say otherwise
  switch (settings.mode) {
  case Mode::Elements:
    return smoothRadiance(point, side);
  case Mode::Lookup:
    return lookupRadiance(point, toEye);
  case Mode::Hybrid:
    break;
  }
  const Material& material = scene_.material(point.triangle);
  const glm::dvec3 emitted = side == Front ? material.emission : glm::dvec3(0.0);
  if (material.reflectance == glm::dvec3(0.0)) return emitted;
  const LightSampler::Estimate direct = light_.irradiance(occluders, point.position, side == Front ? normal : -normal,
                                                          random.light(), settings.lightSamples);
  random.visibility = direct.visibility;
  // L = Le + rho / pi * (E_direct + E_indirect)
  return emitted + material.reflectance / std::numbers::pi * (direct.irradiance + smoothIndirectIrradiance(point, side));
}

} // namespace vlf
