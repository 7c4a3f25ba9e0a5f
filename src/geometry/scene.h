#pragma once
// The static scene: triangles with a diffuse material each. Radiance units are
// whatever the scene file uses; lengths are the file's units.
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vlf {

struct Material {
  std::string name;
  glm::dvec3 reflectance{0.0}; // Lambertian albedo per channel, in [0, 1), both sides
  glm::dvec3 emission{0.0};    // emitted radiance, front (counter-clockwise) side only
  bool emits() const { return emission.x > 0.0 || emission.y > 0.0 || emission.z > 0.0; }
};

// The one rule for a material's colours, for every way a scene is read:
// each says what is wrong with a value, naming the first bad channel, or
// nothing. A reflectance must be in [0, 1) per channel (Lambertian
// interreflection converges only below 1); an emitted radiance finite and
// not negative.
std::optional<std::string> reflectanceProblem(const glm::dvec3& reflectance);
std::optional<std::string> emissionProblem(const glm::dvec3& emission);
// Both, the reflectance first.
std::optional<std::string> materialProblem(const Material& material);

struct Bounds {
  glm::dvec3 lower{0.0}, upper{0.0};
  glm::dvec3 centre() const { return 0.5 * (lower + upper); }
  double radius() const { return 0.5 * glm::length(upper - lower); } // bounding sphere of the box
};

struct Scene {
  std::vector<glm::dvec3> positions;
  std::vector<glm::uvec3> triangles;          // counter-clockwise seen from the front
  std::vector<std::uint32_t> triangleMaterial; // index into materials, one per triangle
  std::vector<Material> materials;

  std::size_t triangleCount() const { return triangles.size(); }
  glm::dvec3 vertex(std::size_t triangle, int corner) const { return positions[triangles[triangle][corner]]; }
  double area(std::size_t triangle) const;
  glm::dvec3 normal(std::size_t triangle) const; // unit, front side; not finite for zero area
  const Material& material(std::size_t triangle) const { return materials[triangleMaterial[triangle]]; }
  Bounds bounds() const; // of the triangles' vertices; all zero when there are none
  bool hasEmitter() const; // whether some triangle's material emits
  // Stable 64-bit hash of geometry and materials: a field file is tied to it.
  // FNV-1a over positions, triangles, triangle materials and the materials'
  // reflectance and emission, in a fixed byte order; names are left out.
  std::uint64_t hash() const;
  // Adds other's triangles and materials (appended, not merged), positions
  // mapped by the affine transform. A mirroring transform has the winding
  // reversed so that each front side stays on the same side of its surface.
  void append(const Scene& other, const glm::dmat4& transform = glm::dmat4(1.0));
};

// Drops degenerate triangles and returns how many were dropped: those with a
// non-finite normal or an area at or below 1e-14 * (bounding diagonal)^2,
// the rounding noise of double precision, so the rule does not depend on the
// scene's unit. Throws InputError naming `source` when no triangle is left.
std::size_t dropDegenerateTriangles(Scene& scene, const std::string& source);

// Scene::normal of every triangle, computed in parallel: the table that the
// field's gather, the object's gather and the shading keep.
std::vector<glm::dvec3> triangleNormals(const Scene& scene);

// Which surface each triangle belongs to, numbered from 0: triangles of one
// material in one plane (a quad's two halves, a wall cut into strips) are one
// surface. Planes agree when their normals do to 1e-6 and their offsets to
// 1e-6 of the bounding radius, so the grouping does not depend on the
// scene's unit or position.
std::vector<std::uint32_t> planarSurfaces(const Scene& scene);

} // namespace vlf
