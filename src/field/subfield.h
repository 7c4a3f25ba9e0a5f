#pragma once
// A parallel subfield (PSF): for one antipodal pair of directions, an n x n
// grid of parallel rays across the scene's bounding sphere. Each ray keeps the
// elements it crosses, sorted along +w; radiance travels both ways between
// consecutive crossings.
#include "geometry/elements.h"
#include "geometry/embree_scene.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace vlf {

struct SubfieldGrid {
  glm::dvec3 u{1, 0, 0}, v{0, 1, 0}, w{0, 0, 1}; // orthonormal, right-handed; w is the pair's direction
  glm::dvec3 centre{0.0};                         // of the scene's bounding sphere
  double radius = 1.0;                            // of the scene's bounding sphere
  int resolution = 1;                             // n rays per side

  SubfieldGrid() = default;
  SubfieldGrid(const glm::dvec3& direction, const glm::dvec3& centre, double radius, int resolution);
  double spacing() const { return 2.0 * radius / resolution; }
  double cellArea() const { return spacing() * spacing(); }
  std::size_t cellCount() const { return std::size_t(resolution) * resolution; }
  // Entry point of ray (i, j) on the window plane at -radius along w.
  glm::dvec3 rayOrigin(int i, int j) const;
  // Grid position (continuous, in cells) of a world point's projection.
  glm::dvec2 cellPosition(const glm::dvec3& point) const;

  // The rays around a point for bilinear interpolation (rays sit at cell
  // centres): the up to four of them on the grid, with their weights (which
  // may be 0), and where each passes relative to the point, in the u-v plane.
  struct RayAround {
    std::size_t ray; // j * n + i
    double weight;
    glm::dvec3 offset;
  };
  struct RaysAround {
    std::array<RayAround, 4> rays;
    int count = 0;
    const RayAround* begin() const { return rays.data(); }
    const RayAround* end() const { return rays.data() + count; }
  };
  RaysAround raysAround(const glm::dvec3& point) const;
};

struct Subfield {
  SubfieldGrid grid;
  // Crossings of ray c = j * n + i are crossings[rayStart[c] .. rayStart[c+1]),
  // element ids sorted by depth along +w.
  std::vector<std::uint32_t> rayStart;
  std::vector<std::uint32_t> crossings;
  std::uint64_t skippedCells = 0; // outside the scene's projected footprint: never traced
  std::uint64_t tracedRays = 0;
};

// Traces every ray of the subfield against the scene with 8-wide packets and
// records all crossings. Deterministic; call from any thread.
Subfield traceSubfield(const EmbreeScene& embree, const Scene& scene, const ElementMesh& elements,
                       const SubfieldGrid& grid);

} // namespace vlf
