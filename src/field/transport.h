#pragma once
// Diffuse transport between element sides, counted over every ray of every
// subfield. A segment between consecutive crossings couples the side of the
// first element that faces +w with the side of the second that faces -w, and
// carries radiance both ways, so the coupling is symmetric. Every ray of every
// subfield is a tube of the same cross-section a and solid angle Omega, so the
// flux a segment carries from a side of radiance L is L * a * Omega: counts are
// all the transport needs (docs/ARCHITECTURE.md, "Transport").
#include "field/communicator.h"
#include "geometry/elements.h"
#include "field/subfield.h"

#include <cstdint>
#include <span>
#include <vector>

namespace vlf {

struct TransportMatrix {
  // Symmetric, CSR over element sides (2 per element): couplings[rowStart[x] ..
  // rowStart[x+1]) are (column side, number of segments), columns ascending.
  std::vector<std::uint64_t> rowStart;
  std::vector<std::uint32_t> column;
  std::vector<std::uint32_t> count;
  // Rays crossing each element (the same for both sides): the discrete
  // projected area, S = crossings * a * Omega, that stands in for pi * area.
  std::vector<std::uint32_t> crossings;
  // Segments from each side out of the scene (to the black background).
  std::vector<std::uint32_t> escapes;
  double fluxPerRay = 0.0; // a * Omega, in scene units^2 * sr

  std::size_t sides() const { return escapes.size(); }
  std::size_t nonZeros() const { return column.size(); }
};

// Which side of element `element` faces direction d.
Side sideFacing(const Scene& scene, const ElementMesh& elements, std::uint32_t element, const glm::dvec3& d);

// The transport of `subfields`. Across the ranks of `communicator`, each
// passes its own subfields and gets every element's crossings and escapes and
// its own part of the rows (parts(sides, ranks)), the others' rows empty:
// each row as the one-process assembly has it, column for column.
TransportMatrix assembleTransport(const Scene& scene, const ElementMesh& elements, std::span<const Subfield> subfields,
                                  double fluxPerRay, Communicator& communicator = oneProcess());

} // namespace vlf
