#pragma once
// The dynamic object in the field's line space (../shared/docs/object-in-field.md).
// Every subfield ray is a line and every segment between two consecutive
// crossings of it a link of the transport (field/transport.h). Placing the
// object cuts the segments it crosses: on a ray whose static segment from
// crossing a to crossing b meets the object at o1 (first) ... ok (last), the
// link a-b loses one segment and a-o1, o1-o2, ..., ok-b gain one each (a or b
// may be the background, which changes an escape instead). The object's
// surface takes part through its lattice cells (DynamicObject::cells), each
// with two sides like a static element. Static crossing counts do not change;
// the object's cells get theirs. The change is symmetric and every side's
// couplings plus escapes still add up to its crossings, so the energy ledger
// stays exact with the object in place.
//
// Crossings are found without tracing: each object cell is rasterised onto
// each subfield's lattice of ray centres, with a tie rule on shared edges
// (a ray through an edge crosses exactly one of the two cells), so a closed
// object is crossed an even number of times by every ray and a ray is cut
// the same way for both of its directions by construction.
#include "object/dynamic_object.h"
#include "field/light_field.h"
#include "object/packed_product.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace vlf {

struct CutTransport {
  // Sides: the static element sides first, then 2 c + k for the object's
  // cell c and side k, from objectSide(c, k).
  std::size_t staticSides = 0, objectSides = 0;
  std::size_t sides() const { return staticSides + objectSides; }
  std::uint32_t objectSide(std::uint32_t cell, Side side) const {
    return std::uint32_t(staticSides) + sideIndex(cell, side);
  }
  // The change of the couplings: each link (a, b) changes G_ab and G_ba by
  // `count` (a link to itself, G_aa, once). Kept as each subfield made them
  // (links[p] for pair p); a pair of sides may appear in several subfields,
  // the counts adding up.
  struct Link {
    std::uint32_t a, b;
    std::int32_t count;
  };
  std::vector<std::vector<Link>> links;
  std::vector<std::int32_t> escapeChange;       // per side
  std::vector<std::uint32_t> objectCrossings;   // per object cell: rays crossing it, over every subfield
  std::uint64_t cutRays = 0;                    // rays the object crosses
  std::uint64_t objectHits = 0;                 // their crossings with it

  // y += (Delta G) x over all sides, in single precision
  // (object/packed_product.h). The pairs are taken in fixed chunks, each
  // scattered into a buffer of its own, so the sums are the same for any
  // thread count.
  void addProduct(const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& y, ProductBuffers& buffers) const;
};

// Deterministic for any thread count. `scene` is the field's static scene.
CutTransport cutTransport(const Scene& scene, const LightField& field, const DynamicObject& object);

} // namespace vlf
