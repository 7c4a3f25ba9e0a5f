#include "object/dynamic_object.h"

#include "util/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

namespace vlf {

namespace {

// Triangles meeting at a lattice vertex share its sample when their normals
// are within this angle of the first one's: a tessellated sphere (faces a
// few degrees apart) shades smoothly, a cube's faces (90 degrees) stay flat.
const double creaseCosine = std::cos(30.0 * std::numbers::pi / 180.0);

std::string formatVector(const glm::dvec3& v) {
  std::ostringstream s;
  s << v.x << "," << v.y << "," << v.z;
  return s.str();
}

bool isFinite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Index of lattice vertex (a, b), a + b <= m, of a triangle cut m x m: row b
// holds m + 1 - b vertices.
std::uint64_t latticeVertexIndex(std::uint64_t m, std::uint64_t a, std::uint64_t b) {
  return b * (m + 1) - b * (b - 1) / 2 + a;
}

// Mesh vertices at exactly the same position are one, so that meshes stored
// with a vertex per face corner still weld and can be found closed.
std::vector<std::uint32_t> weldPositions(const Scene& mesh) {
  std::map<std::tuple<double, double, double>, std::uint32_t> ids;
  std::vector<std::uint32_t> welded(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec3& p = mesh.positions[i];
    welded[i] = ids.try_emplace({p.x, p.y, p.z}, std::uint32_t(ids.size())).first->second;
  }
  return welded;
}

// Closed: every directed edge is used once and its reverse once, so each edge
// has a triangle on either side, wound alike.
bool isClosed(const Scene& mesh, const std::vector<std::uint32_t>& welded) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const glm::uvec3& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) ++uses[{welded[t[c]], welded[t[(c + 1) % 3]]}];
  for (const auto& [edge, count] : uses) {
    const auto reverse = uses.find({edge.second, edge.first});
    if (count != 1 || reverse == uses.end() || reverse->second != 1) return false;
  }
  return true;
}

bool isConvex(const Scene& mesh, double radius) {
  if (double(mesh.triangleCount()) * double(mesh.positions.size()) > DynamicObject::convexityTestLimit) return false;
  // Rounding of the planes, relative to the object's size.
  const double tolerance = 1e-9 * radius;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::dvec3 n = mesh.normal(t), p = mesh.vertex(t, 0);
    for (const glm::dvec3& q : mesh.positions)
      if (glm::dot(n, q - p) > tolerance) return false;
  }
  return true;
}

} // namespace

glm::dmat3 ObjectTransform::rotation() const {
  const glm::dvec3 r = rotationDegrees * (std::numbers::pi / 180.0);
  const double cx = std::cos(r.x), sx = std::sin(r.x), cy = std::cos(r.y), sy = std::sin(r.y), cz = std::cos(r.z),
               sz = std::sin(r.z);
  // GLM matrices are column-major: each inner triple is a column.
  const glm::dmat3 rx(1, 0, 0, 0, cx, sx, 0, -sx, cx);
  const glm::dmat3 ry(cy, 0, -sy, 0, 1, 0, sy, 0, cy);
  const glm::dmat3 rz(cz, sz, 0, -sz, cz, 0, 0, 0, 1);
  return rz * ry * rx;
}

glm::dmat4 ObjectTransform::matrix() const {
  glm::dmat4 m(rotation() * scale);
  m[3] = glm::dvec4(translation, 1.0);
  return m;
}

void ObjectTransform::validate() const {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw ParameterError("scale", std::to_string(scale) + ": must be a positive number");
  if (!isFinite(rotationDegrees))
    throw ParameterError("rotationDegrees", formatVector(rotationDegrees) + ": must be finite angles in degrees");
  if (!isFinite(translation))
    throw ParameterError("translation", formatVector(translation) + ": must be a finite position");
}

DynamicObject::DynamicObject(Scene mesh, const std::string& name, const ObjectTransform& transform,
                             std::optional<glm::dvec3> colour, double sampleSpacing)
    : name_(name), local_(std::move(mesh)) {
  dropDegenerateTriangles(local_, "object " + name);
  if (colour) {
    if (!isFinite(*colour) || glm::any(glm::lessThan(*colour, glm::dvec3(0.0))) ||
        glm::any(glm::greaterThanEqual(*colour, glm::dvec3(1.0))))
      throw ParameterError("colour", formatVector(*colour) + ": each reflectance must be in [0, 1)");
    for (Material& m : local_.materials) m.reflectance = *colour;
  }
  for (std::size_t t = 0; t < local_.triangleCount(); ++t) emits_ = emits_ || local_.material(t).emits();
  if (!(sampleSpacing > 0.0) || !std::isfinite(sampleSpacing))
    throw ParameterError("sampleSpacing", std::to_string(sampleSpacing) + ": must be a positive fraction of the object's radius");

  const Bounds bounds = local_.bounds();
  localCentre_ = bounds.centre();
  for (const glm::uvec3& t : local_.triangles)
    for (int c = 0; c < 3; ++c) localRadius_ = std::max(localRadius_, glm::distance(local_.positions[t[c]], localCentre_));
  closed_ = isClosed(local_, weldPositions(local_));
  convex_ = closed_ && isConvex(local_, localRadius_);
  buildSamples(sampleSpacing);
  for (std::size_t t = 0; t < local_.triangleCount(); ++t) localTriangleNormals_.push_back(local_.normal(t));
  triangleNormals_.resize(localTriangleNormals_.size());
  world_ = local_;
  moveTo(transform);
}

void DynamicObject::buildSamples(double sampleSpacing) {
  lattice_ = ElementMesh(local_, sampleSpacing * localRadius_, ElementUse::Lattice);
  const std::vector<std::uint32_t> welded = weldPositions(local_);
  const std::size_t triangles = local_.triangleCount();

  firstLatticeVertex_.assign(triangles + 1, 0);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint64_t m = lattice_.subdivision(t);
    firstLatticeVertex_[t + 1] = firstLatticeVertex_[t] + (m + 1) * (m + 2) / 2;
  }
  latticeSample_.assign(firstLatticeVertex_.back(), 0);

  // A lattice vertex is known by what it lies on: a mesh vertex, or step k of
  // m along the edge between two mesh vertices (counted from the lower id), or
  // the inside of one triangle. Vertices with the same key coincide.
  using Key = std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, std::uint32_t>;
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  struct Cluster {
    glm::dvec3 normal;
    std::uint32_t material, sample;
  };
  std::map<Key, std::vector<Cluster>> clusters;
  samples_.clear();
  for (std::uint32_t t = 0; t < triangles; ++t) {
    const std::uint32_t m = lattice_.subdivision(t);
    const glm::uvec3 v(welded[local_.triangles[t][0]], welded[local_.triangles[t][1]], welded[local_.triangles[t][2]]);
    const glm::dvec3 p0 = local_.vertex(t, 0), e1 = local_.vertex(t, 1) - p0, e2 = local_.vertex(t, 2) - p0;
    const glm::dvec3 normal = local_.normal(t);
    const std::uint32_t material = local_.triangleMaterial[t];
    const auto edgeKey = [&](std::uint32_t from, std::uint32_t to, std::uint32_t step) {
      return from < to ? Key{from, to, m, step} : Key{to, from, m, m - step};
    };
    for (std::uint32_t b = 0; b <= m; ++b)
      for (std::uint32_t a = 0; a + b <= m; ++a) {
        std::optional<Key> key;
        if (a == 0 && b == 0) key = Key{v[0], none, 0, 0};
        else if (a == m) key = Key{v[1], none, 0, 0};
        else if (b == m) key = Key{v[2], none, 0, 0};
        else if (b == 0) key = edgeKey(v[0], v[1], a);
        else if (a == 0) key = edgeKey(v[0], v[2], b);
        else if (a + b == m) key = edgeKey(v[1], v[2], b);
        std::uint32_t sample = none;
        std::vector<Cluster>* group = key ? &clusters[*key] : nullptr;
        if (group)
          for (const Cluster& c : *group)
            if (c.material == material && glm::dot(c.normal, normal) > creaseCosine) sample = c.sample;
        if (sample == none) {
          sample = std::uint32_t(samples_.size());
          const glm::dvec3 position = p0 + (double(a) / m) * e1 + (double(b) / m) * e2;
          samples_.push_back({position, glm::dvec3(0.0), position, glm::dvec3(0.0),
                              local_.materials[material].reflectance, 0.0});
          if (group) group->push_back({normal, material, sample});
        }
        latticeSample_[firstLatticeVertex_[t] + latticeVertexIndex(m, a, b)] = sample;
      }
  }

  // Each lattice cell gives a third of its area, and of its area-weighted
  // normal, to each of its corners.
  for (std::size_t e = 0; e < lattice_.size(); ++e) {
    const std::uint32_t t = lattice_.parent(e), m = lattice_.subdivision(t);
    const double third = lattice_.area(e) / 3.0;
    for (const glm::dvec2& corner : lattice_.latticeCorners(e)) {
      const auto a = std::uint64_t(std::lround(corner.x * m)), b = std::uint64_t(std::lround(corner.y * m));
      Sample& s = samples_[latticeSample_[firstLatticeVertex_[t] + latticeVertexIndex(m, a, b)]];
      s.localArea += third;
      s.localNormal += third * local_.normal(t);
    }
  }
  for (Sample& s : samples_) s.localNormal = glm::normalize(s.localNormal);
}

void DynamicObject::moveTo(const ObjectTransform& transform) {
  transform.validate();
  transform_ = transform;
  const glm::dmat4 m = transform.matrix();
  const glm::dmat3 r = transform.rotation();
  for (std::size_t i = 0; i < local_.positions.size(); ++i)
    world_.positions[i] = glm::dvec3(m * glm::dvec4(local_.positions[i], 1.0));
  for (Sample& s : samples_) {
    s.position = glm::dvec3(m * glm::dvec4(s.localPosition, 1.0));
    s.normal = r * s.localNormal;
  }
  for (std::size_t t = 0; t < triangleNormals_.size(); ++t) triangleNormals_[t] = r * localTriangleNormals_[t];
  centre_ = glm::dvec3(m * glm::dvec4(localCentre_, 1.0));
  radius_ = transform.scale * localRadius_;
  embree_ = std::make_unique<EmbreeScene>(world_);
}

std::array<std::uint32_t, 3> DynamicObject::cellSamples(std::size_t cell) const {
  const std::uint32_t t = lattice_.parent(cell), m = lattice_.subdivision(t);
  const auto corners = lattice_.latticeCorners(cell);
  std::array<std::uint32_t, 3> result{};
  for (int k = 0; k < 3; ++k) {
    const auto a = std::uint64_t(std::lround(corners[k].x * m)), b = std::uint64_t(std::lround(corners[k].y * m));
    result[k] = latticeSample_[firstLatticeVertex_[t] + latticeVertexIndex(m, a, b)];
  }
  return result;
}

DynamicObject::Interpolation DynamicObject::interpolation(std::uint32_t triangle, double u, double v) const {
  const std::uint32_t element = lattice_.elementAt(triangle, u, v), m = lattice_.subdivision(triangle);
  const auto c = lattice_.latticeCorners(element);
  // Barycentric coordinates of (u, v) in the lattice cell.
  const glm::dvec2 d1 = c[1] - c[0], d2 = c[2] - c[0], p = glm::dvec2(u, v) - c[0];
  const double det = d1.x * d2.y - d1.y * d2.x;
  const double w1 = (p.x * d2.y - p.y * d2.x) / det, w2 = (d1.x * p.y - d1.y * p.x) / det;
  // A float hit may fall a hair outside its cell: clamp onto it.
  std::array<double, 3> w{std::max(0.0, 1.0 - w1 - w2), std::max(0.0, w1), std::max(0.0, w2)};
  const double sum = w[0] + w[1] + w[2];
  Interpolation result;
  for (int k = 0; k < 3; ++k) {
    const auto a = std::uint64_t(std::lround(c[k].x * m)), b = std::uint64_t(std::lround(c[k].y * m));
    result.sample[k] = latticeSample_[firstLatticeVertex_[triangle] + latticeVertexIndex(m, a, b)];
    result.weight[k] = w[k] / sum;
  }
  return result;
}

Scene placeObject(const Scene& staticScene, const DynamicObject& object) {
  Scene combined = staticScene;
  combined.append(object.mesh());
  return combined;
}

} // namespace vlf
