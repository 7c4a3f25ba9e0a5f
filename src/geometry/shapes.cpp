#include "geometry/shapes.h"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace vlf {

namespace {

Material objectMaterial() { return Material{"object", glm::dvec3(0.8), glm::dvec3(0.0)}; }

// Adds triangle (a, b, c), reordered if needed so that it is counter-clockwise
// seen from outside a shape that is star-shaped around the origin.
void addOutwardTriangle(Scene& scene, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const glm::dvec3& pa = scene.positions[a];
  const glm::dvec3 normal = glm::cross(scene.positions[b] - pa, scene.positions[c] - pa);
  const glm::dvec3 centroid = pa + scene.positions[b] + scene.positions[c];
  if (glm::dot(normal, centroid) < 0.0) std::swap(b, c);
  scene.triangles.emplace_back(a, b, c);
  scene.triangleMaterial.push_back(0);
}

Scene icosahedron() {
  Scene scene;
  scene.materials.push_back(objectMaterial());
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  // The 12 vertices are the cyclic permutations of (0, ±1, ±phi).
  for (int axis = 0; axis < 3; ++axis)
    for (double one : {-1.0, 1.0})
      for (double golden : {-phi, phi}) {
        glm::dvec3 p(0.0);
        p[(axis + 1) % 3] = one;
        p[(axis + 2) % 3] = golden;
        scene.positions.push_back(glm::normalize(p));
      }
  // The faces are the triples of mutually adjacent vertices; adjacent
  // vertices are the closest pairs.
  double edge = std::numeric_limits<double>::infinity();
  for (std::size_t j = 1; j < scene.positions.size(); ++j)
    edge = std::min(edge, glm::distance(scene.positions[0], scene.positions[j]));
  const auto adjacent = [&](std::uint32_t i, std::uint32_t j) {
    return glm::distance(scene.positions[i], scene.positions[j]) < 1.01 * edge;
  };
  const auto count = static_cast<std::uint32_t>(scene.positions.size());
  for (std::uint32_t i = 0; i < count; ++i)
    for (std::uint32_t j = i + 1; j < count; ++j)
      for (std::uint32_t k = j + 1; k < count; ++k)
        if (adjacent(i, j) && adjacent(j, k) && adjacent(i, k)) addOutwardTriangle(scene, i, j, k);
  return scene;
}

// Splits every triangle into four, the new vertices projected onto the unit
// sphere; each edge's midpoint is made once so that vertices stay shared.
Scene subdivide(const Scene& coarse) {
  Scene fine;
  fine.materials = coarse.materials;
  fine.positions = coarse.positions;
  std::unordered_map<std::uint64_t, std::uint32_t> midpointOfEdge;
  const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
    const auto [entry, isNew] = midpointOfEdge.try_emplace(key, static_cast<std::uint32_t>(fine.positions.size()));
    if (isNew) fine.positions.push_back(glm::normalize(fine.positions[a] + fine.positions[b]));
    return entry->second;
  };
  for (const glm::uvec3& t : coarse.triangles) {
    const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    // Each child keeps its parent's counter-clockwise order.
    for (const glm::uvec3 child : {glm::uvec3(t[0], ab, ca), glm::uvec3(t[1], bc, ab), glm::uvec3(t[2], ca, bc),
                                   glm::uvec3(ab, bc, ca)}) {
      fine.triangles.push_back(child);
      fine.triangleMaterial.push_back(0);
    }
  }
  return fine;
}

} // namespace

Scene makeCube() {
  Scene cube;
  cube.materials.push_back(objectMaterial());
  for (int i = 0; i < 8; ++i) cube.positions.emplace_back((i & 1) - 0.5, ((i >> 1) & 1) - 0.5, ((i >> 2) & 1) - 0.5);
  // Each face: the corners with coordinate `axis` equal to `side`, in the
  // order (0,0) (1,0) (1,1) (0,1) of the other two coordinates.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3), fixed = side << axis;
      const auto corner00 = static_cast<std::uint32_t>(fixed), corner10 = static_cast<std::uint32_t>(fixed | u),
                 corner11 = static_cast<std::uint32_t>(fixed | u | v), corner01 = static_cast<std::uint32_t>(fixed | v);
      addOutwardTriangle(cube, corner00, corner10, corner11);
      addOutwardTriangle(cube, corner00, corner11, corner01);
    }
  return cube;
}

Scene makeSphere(int subdivisions) {
  // A sanity limit: 20 * 4^10 is already 21 million triangles.
  if (subdivisions < 0 || subdivisions > 10)
    throw std::invalid_argument("makeSphere: subdivisions must be in [0, 10], got " + std::to_string(subdivisions));
  Scene sphere = icosahedron();
  for (int level = 0; level < subdivisions; ++level) sphere = subdivide(sphere);
  return sphere;
}

std::optional<Scene> builtinShape(const std::string& name) {
  if (name == "cube") return makeCube();
  if (name == "sphere") return makeSphere();
  return std::nullopt;
}

} // namespace vlf
