#pragma once
// The dynamic object as a participant in the field's own transport
// (../shared/docs/object-in-field.md). For one placement:
//   1. cut_rays: the links the object cuts and makes, Delta G;
//   2. the direct light, exact, with the object as an occluder: its change on
//      every static element side (object_shadows' soft mode), and the object's
//      own at its samples (object_lights, the object shadowing itself unless
//      it is convex);
//   3. the balance over static and object sides together,
//          C_x U_x = C_x q_x + rho_x (G' U)_x,   G' = G + Delta G,
//      solved for the change from the static solution (warm start): the
//      residual of the static U under G' and the new direct light is
//          r = C Delta q + rho (Delta G U)   on static sides,
//          r = rho (G' U)                    on object sides (U = q there),
//      non-zero only where the object cuts links, casts a shadow, or is;
//      (C / rho - G') dU = r / rho is symmetric positive definite like the
//      static system, so conjugate gradients solve it, stopped on the residual
//      power relative to the first residual's: every bounce between the object
//      and the scene, none counted twice.
// U is what the field carries: the reflected radiance R when the direct light
// is sampled apart (q = rho E_direct / pi, plus the object's emission), the
// whole radiance B otherwise (q = Le). The update always starts again from the
// static state, so a placement's result does not depend on earlier ones.
#include "object/cut_rays.h"
#include "object/dynamic_object.h"
#include "object/shading.h"
#include "object/shadows.h"
#include "field/propagation.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <vector>

namespace vlf {

struct FieldUpdateSettings {
  int lightSamples = 16;    // shadow rays per light and point, for the object's samples and the static elements
  // On the residual power, relative to the change's first residual: 1e-2
  // changes the delta error against the path tracer by under 0.1% of the
  // change in the four cases of docs/BENCHMARKS.md, and takes 5 iterations for 8.
  double tolerance = 1e-2;
  int maxIterations = 200;
  void validate() const;    // InputError naming the value
};

// The energy of the field with the object in it, over every side (scene
// units^2 * radiance * sr, per channel): emitted = absorbedByScene +
// absorbedByObject + escaped + unshot + quadrature, exactly, at every
// iterate (quadrature as in LedgerEntry, field/propagation.h).
struct CoupledLedger {
  glm::dvec3 emitted{0.0}, absorbedByScene{0.0}, absorbedByObject{0.0}, escaped{0.0}, unshot{0.0}, quadrature{0.0};
  // What the object takes out of the field: the flux arriving at its sides.
  glm::dvec3 interceptedByObject{0.0};
  double imbalance() const; // |emitted - the rest| / emitted, max over channels
};

struct FieldUpdate {
  ObjectLighting lighting; // the object's light at its samples (mode Full's layout)
  ElementChanges changes;  // the change of every static element side
  CoupledLedger ledger;
  int iterations = 0;
  double residual = 0.0;   // final residual power relative to the first
  std::uint64_t cutRays = 0, objectHits = 0;
  double secondsCut = 0.0, secondsDirect = 0.0, secondsSolve = 0.0;
};

// The ledger, the solve and the timing, for --report and the summaries.
nlohmann::json fieldUpdateJson(const FieldUpdate& update);

class FieldCoupling {
public:
  // The static side, computed once per field: U, G U, per-side constants.
  // Keeps a reference to `statics`, which must outlive it.
  explicit FieldCoupling(const ObjectShading& statics);

  FieldUpdate place(const DynamicObject& object, const FieldUpdateSettings& settings = {}) const;

  const ObjectShading& statics() const { return statics_; }

private:
  // The static transport's upper half (it is symmetric): half the memory to
  // stream per product, the solve's main cost.
  // Strictly above the diagonal, with the diagonal (a side's links to
  // itself) apart, so that the inner loop has no test.
  struct HalfTransport {
    static constexpr std::size_t chunks = ProductBuffers::chunks;
    std::vector<std::uint64_t> rowStart;
    std::vector<std::uint32_t> column;
    std::vector<float> count, diagonal;  // segment counts, exact in a float
    std::vector<std::size_t> chunkStart; // chunks + 1 row bounds
    HalfTransport() = default;
    explicit HalfTransport(const TransportMatrix& G);
    // y[0, n) = G x, in single precision (object/packed_product.h).
    void multiply(const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& y, ProductBuffers& buffers) const;
  };

  // One placement's steps (field_update.cpp), over its system of sides.
  struct System;
  void directLight(const DynamicObject& object, const FieldUpdateSettings& settings, ObjectLighting& lighting,
                   std::vector<glm::dvec3>& directChange) const;
  void assemble(const DynamicObject& object, const CutTransport& cut, const ObjectLighting& lighting, System& system,
                ProductBuffers& buffers) const;
  void solve(System& system, const CutTransport& cut, const FieldUpdateSettings& settings, FieldUpdate& result,
             ProductBuffers& buffers) const;
  CoupledLedger ledger(const System& system) const;
  ElementChanges staticChanges(const System& system, const CutTransport& cut, ProductBuffers& buffers) const;
  void objectLighting(const System& system, const CutTransport& cut, const DynamicObject& object,
                      ObjectLighting& lighting) const;

  const ObjectShading& statics_;
  HalfTransport half_;
  bool directApart_; // the field carries R, the emitters' first bounce sampled apart
  std::vector<glm::dvec3> U_, GU_, reflectance_, emission_, q_;
  std::vector<double> crossings_;
  glm::dvec3 emittedPower_{0.0};
};

} // namespace vlf
