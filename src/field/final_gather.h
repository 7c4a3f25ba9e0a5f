#pragma once
// The final gather: the light of elements the rays sample too thinly, read
// from the solved field around them instead of from their own crossings.
//
// An element's irradiance from the transport, E_x = pi (G B)_x / C_x, is the
// mean of the radiance its C_x crossings bring. A facet smaller than the ray
// spacing has a handful of crossings, or none (then the solve gives it no
// light at all), so finely tessellated surfaces render blotched. Such elements
// take their irradiance from a gather: the radiance arriving from every
// direction, bilinear over the four rays around a point. Neighbouring ones of
// one surface share that gather, since the field resolves nothing finer than
// its ray spacing: a patch half a spacing across reads one set of incoming
// radiance, and each element integrates it over its own hemisphere. So the
// gather's cost follows the surface's area, not its tessellation.
#include "field/light_field.h"
#include "geometry/elements.h"
#include "geometry/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace vlf {

// Elements under a quarter of a patch's cell with fewer crossings than this
// take their light from the gather (and all that no ray crosses). 64
// crossings bring the transport's estimate to about the gather's noise; a
// larger element keeps its own, since a gather within a ray spacing of a
// solid's inner face reads rays that pass outside it.
constexpr std::uint32_t finalGatherBelow = 64;

// Which elements the final gather lights, grouped into patches that read one
// gather.
struct GatherPatches {
  struct Patch {
    glm::dvec3 centre{0.0}; // area-weighted centroid of its elements
    glm::dvec3 normal{0.0}; // area-weighted mean of their unit normals, unit
    // How far the elements' corners reach beyond the centre's plane along
    // +normal and -normal (each >= 0).
    double above = 0.0, below = 0.0;
  };
  std::vector<Patch> patches;
  // Patch p's elements are members[start[p] .. start[p + 1]), ascending.
  std::vector<std::uint32_t> start, members;

  std::size_t size() const { return patches.size(); }
  std::span<const std::uint32_t> elementsOf(std::size_t p) const {
    return {members.data() + start[p], members.data() + start[p + 1]};
  }
};

// The elements above (under cellSize^2 / 4 with fewer than
// finalGatherBelow crossings, or with none), in patches: those
// whose centroids fall in one cube of side cellSize (on a lattice from the
// scene's lower corner), whose normals are within 25 degrees of the patch's
// first element's and whose centroids lie within cellSize / 4 of its plane,
// so that opposite faces of a thin solid, or two surfaces stacked closer than
// a cell, never share one. The parts of a cell cut along a contact lie on
// either side of it, so each is a patch of its own, and only when no ray
// crosses it: its own crossings see the right side of the contact. The same
// patches for any thread count.
GatherPatches gatherPatches(const Scene& scene, const ElementMesh& elements, std::span<const std::uint32_t> crossings,
                            double cellSize);

// Sets the irradiance and radiance of both sides of the elements above from
// their patches' gathers, in patches half the ray spacing across.
// `directSampled`: the solution's direct irradiance is the emitters' own, so
// the gather reads only reflected light; otherwise it reads the emitters'
// too, as the rest of the field does. The solve's ledger stands: it counted
// each element's light as its crossings carry it, and the gather estimates
// the same light with less noise.
void finalGather(const Scene& scene, LightField& field, bool directSampled, bool quiet);

} // namespace vlf
