#include "geometry/scene.h"

#include "util/error.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace vlf {

namespace {

glm::dvec3 unnormalizedNormal(const Scene& scene, std::size_t triangle) {
  const glm::dvec3 a = scene.vertex(triangle, 0);
  return glm::cross(scene.vertex(triangle, 1) - a, scene.vertex(triangle, 2) - a);
}

bool isFinite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// `rule` and the first channel that breaks it ("..., but green is 1"), the
// value in the shortest text that reads back as it (1.0000001 is not 1).
template <typename Bad>
std::optional<std::string> channelProblem(const glm::dvec3& v, Bad bad, const char* rule) {
  constexpr const char* channelNames[3] = {"red", "green", "blue"};
  for (int c = 0; c < 3; ++c) {
    if (!bad(v[c])) continue;
    char text[32];
    return std::string(rule) + ", but " + channelNames[c] + " is " +
           std::string(text, std::to_chars(text, text + sizeof text, v[c]).ptr);
  }
  return std::nullopt;
}

// FNV-1a over an explicit little-endian byte order, so that the hash (and the
// field files tied to it) is the same on every platform.
class Fnv1a64 {
public:
  void add(std::uint64_t value, int bytes = 8) {
    for (int i = 0; i < bytes; ++i) {
      state_ ^= (value >> (8 * i)) & 0xffu;
      state_ *= 1099511628211ull;
    }
  }
  void add(double value) { add(std::bit_cast<std::uint64_t>(value == 0.0 ? 0.0 : value)); } // -0 == +0
  void add(const glm::dvec3& v) {
    add(v.x);
    add(v.y);
    add(v.z);
  }
  std::uint64_t value() const { return state_; }

private:
  std::uint64_t state_ = 14695981039346656037ull;
};

} // namespace

std::optional<std::string> reflectanceProblem(const glm::dvec3& reflectance) {
  return channelProblem(
      reflectance, [](double r) { return !(r >= 0.0 && r < 1.0); }, "reflectance must be in [0, 1) per channel");
}

std::optional<std::string> emissionProblem(const glm::dvec3& emission) {
  return channelProblem(
      emission, [](double e) { return !(e >= 0.0) || std::isinf(e); },
      "emitted radiance must be finite and not negative");
}

std::optional<std::string> materialProblem(const Material& material) {
  if (auto problem = reflectanceProblem(material.reflectance)) return problem;
  return emissionProblem(material.emission);
}

double Scene::area(std::size_t triangle) const { return 0.5 * glm::length(unnormalizedNormal(*this, triangle)); }

glm::dvec3 Scene::normal(std::size_t triangle) const { return glm::normalize(unnormalizedNormal(*this, triangle)); }

Bounds Scene::bounds() const {
  if (triangles.empty()) return Bounds{};
  Bounds box{glm::dvec3(std::numeric_limits<double>::infinity()), glm::dvec3(-std::numeric_limits<double>::infinity())};
  for (const glm::uvec3& triangle : triangles)
    for (int corner = 0; corner < 3; ++corner) {
      box.lower = glm::min(box.lower, positions[triangle[corner]]);
      box.upper = glm::max(box.upper, positions[triangle[corner]]);
    }
  return box;
}

bool Scene::hasEmitter() const {
  return std::any_of(triangleMaterial.begin(), triangleMaterial.end(),
                     [this](std::uint32_t material) { return materials[material].emits(); });
}

std::uint64_t Scene::hash() const {
  // Names are left out on purpose: renaming a material changes no radiance.
  Fnv1a64 fnv;
  fnv.add(positions.size());
  for (const glm::dvec3& position : positions) fnv.add(position);
  fnv.add(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int corner = 0; corner < 3; ++corner) fnv.add(triangles[t][corner], 4);
    fnv.add(triangleMaterial[t], 4);
  }
  fnv.add(materials.size());
  for (const Material& material : materials) {
    fnv.add(material.reflectance);
    fnv.add(material.emission);
  }
  return fnv.value();
}

void Scene::append(const Scene& other, const glm::dmat4& transform) {
  constexpr std::size_t maxIndex = std::numeric_limits<std::uint32_t>::max();
  if (positions.size() + other.positions.size() > maxIndex || materials.size() + other.materials.size() > maxIndex)
    throw std::length_error("Scene::append: more than 2^32 vertices or materials");
  const auto positionOffset = static_cast<std::uint32_t>(positions.size());
  const auto materialOffset = static_cast<std::uint32_t>(materials.size());
  // A mirroring transform turns counter-clockwise into clockwise: swapping two
  // corners keeps the front side on the same physical side of the surface.
  const bool mirrors = glm::determinant(glm::dmat3(transform)) < 0.0;

  for (const glm::dvec3& position : other.positions) positions.push_back(glm::dvec3(transform * glm::dvec4(position, 1.0)));
  for (glm::uvec3 triangle : other.triangles) {
    triangle += glm::uvec3(positionOffset);
    if (mirrors) std::swap(triangle[1], triangle[2]);
    triangles.push_back(triangle);
  }
  for (std::uint32_t material : other.triangleMaterial) triangleMaterial.push_back(material + materialOffset);
  materials.insert(materials.end(), other.materials.begin(), other.materials.end());
}

std::size_t dropDegenerateTriangles(Scene& scene, const std::string& source) {
  const std::size_t total = scene.triangleCount();
  if (total == 0) throw InputError(source + ": no triangles");

  // Relative to the scene's size so that the rule does not depend on the unit:
  // the cross product of edges of length L carries a rounding error of about
  // 1e-16 L^2, so an area below 1e-14 diagonal^2 is rounding noise and its
  // normal has no meaningful direction. Non-finite vertices are left out of
  // the size so that they cannot poison the threshold.
  glm::dvec3 lower(std::numeric_limits<double>::infinity()), upper(-std::numeric_limits<double>::infinity());
  for (const glm::uvec3& triangle : scene.triangles)
    for (int corner = 0; corner < 3; ++corner)
      if (const glm::dvec3& p = scene.positions[triangle[corner]]; isFinite(p)) {
        lower = glm::min(lower, p);
        upper = glm::max(upper, p);
      }
  const double diagonal = glm::all(glm::lessThanEqual(lower, upper)) ? glm::length(upper - lower) : 0.0;
  const double minimumArea = 1e-14 * diagonal * diagonal;

  std::size_t kept = 0;
  for (std::size_t t = 0; t < total; ++t) {
    const double area = scene.area(t);
    // Written so that a NaN area counts as degenerate.
    const bool degenerate = !(area > minimumArea && std::isfinite(area) && isFinite(scene.normal(t)));
    if (degenerate) continue;
    scene.triangles[kept] = scene.triangles[t];
    scene.triangleMaterial[kept] = scene.triangleMaterial[t];
    ++kept;
  }
  if (kept == 0) throw InputError(source + ": all " + std::to_string(total) + " triangles are degenerate (zero area)");
  scene.triangles.resize(kept);
  scene.triangleMaterial.resize(kept);
  return total - kept;
}

std::vector<glm::dvec3> triangleNormals(const Scene& scene) {
  std::vector<glm::dvec3> normals(scene.triangleCount());
  tbb::parallel_for(std::size_t(0), normals.size(), [&](std::size_t t) { normals[t] = scene.normal(t); });
  return normals;
}

std::vector<std::uint32_t> planarSurfaces(const Scene& scene) {
  const Bounds bounds = scene.bounds();
  const double scale = std::max(bounds.radius(), 1e-300);
  const auto quantise = [](double v) { return std::int64_t(std::llround(v * 1e6)); };
  // Each triangle's plane and material as a key, then the triangles sorted
  // by it: O(n log n) in parallel, where a map of a million planes took a
  // second of a render.
  using Key = std::tuple<std::uint32_t, std::int64_t, std::int64_t, std::int64_t, std::int64_t>;
  const std::size_t count = scene.triangleCount();
  std::vector<Key> keys(count);
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t t) {
    const glm::dvec3 n = scene.normal(t);
    const double offset = glm::dot(n, scene.vertex(t, 0) - bounds.centre()) / scale;
    keys[t] = {scene.triangleMaterial[t], quantise(n.x), quantise(n.y), quantise(n.z), quantise(offset)};
  });
  std::vector<std::uint32_t> order(count);
  std::iota(order.begin(), order.end(), std::uint32_t(0));
  tbb::parallel_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  // A provisional id per run of equal keys, then ids renumbered in the order
  // of each surface's first triangle.
  std::vector<std::uint32_t> run(count);
  std::uint32_t runs = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (k > 0 && keys[order[k]] != keys[order[k - 1]]) ++runs;
    run[order[k]] = runs;
  }
  std::vector<std::uint32_t> renumbered(count == 0 ? 0 : runs + 1, std::numeric_limits<std::uint32_t>::max()),
      surface(count);
  std::uint32_t next = 0;
  for (std::size_t t = 0; t < count; ++t) {
    std::uint32_t& id = renumbered[run[t]];
    if (id == std::numeric_limits<std::uint32_t>::max()) id = next++;
    surface[t] = id;
  }
  return surface;
}

} // namespace vlf
