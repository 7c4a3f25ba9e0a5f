#include "object/field_update.h"

#include "field/emitters.h"
#include "util/error.h"
#include "util/seconds.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vlf {

namespace {
using Field3 = std::vector<glm::dvec3>;

} // namespace

FieldCoupling::HalfTransport::HalfTransport(const TransportMatrix& G) {
  rowStart.assign(G.sides() + 1, 0);
  diagonal.assign(G.sides(), 0.0f);
  for (std::size_t r = 0; r < G.sides(); ++r) {
    for (std::uint64_t k = G.rowStart[r]; k < G.rowStart[r + 1]; ++k)
      if (G.column[k] == r) {
        diagonal[r] = float(G.count[k]);
      } else if (G.column[k] > r) {
        column.push_back(G.column[k]);
        count.push_back(float(G.count[k]));
      }
    rowStart[r + 1] = column.size();
  }
  // Fixed chunks of about equal work, whatever the thread count.
  chunkStart.push_back(0);
  for (std::size_t r = 0; r < G.sides(); ++r)
    if (rowStart[r + 1] * chunks >= column.size() * chunkStart.size() && chunkStart.size() < chunks)
      chunkStart.push_back(r + 1);
  while (chunkStart.size() <= chunks) chunkStart.push_back(G.sides());
}

void FieldCoupling::HalfTransport::multiply(const Field3& x, Field3& y, ProductBuffers& buffers) const {
  // Each chunk gathers its rows' upper half and scatters the lower half into
  // a buffer of its own; the buffers are added in chunk order, so the sums do
  // not depend on the threads.
  const std::size_t n = rowStart.size() - 1;
  buffers.packOperand(x);
  const std::vector<Packed>& packed = buffers.operand;
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    std::vector<Packed>& lower = buffers.chunk[c];
    lower.assign(n, Packed{_mm_setzero_ps()});
    for (std::size_t r = chunkStart[c]; r < chunkStart[c + 1]; ++r) {
      const Packed xr = packed[r];
      Packed sum{_mm_setzero_ps()};
      multiplyAdd(sum, diagonal[r], xr);
      for (std::uint64_t k = rowStart[r]; k < rowStart[r + 1]; ++k) {
        multiplyAdd(sum, count[k], packed[column[k]]);
        multiplyAdd(lower[column[k]], count[k], xr);
      }
      lower[r].v = _mm_add_ps(lower[r].v, sum.v);
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t r = rows.begin(); r != rows.end(); ++r) y[r] = buffers.chunkSum(r);
  });
}

namespace {

// Sum of a per-side quantity, in a fixed order (blocks combined left to right).
template <class F> glm::dvec3 sumOver(std::size_t n, F f) {
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1024), glm::dvec3(0.0),
      [&](const tbb::blocked_range<std::size_t>& range, glm::dvec3 sum) {
        for (std::size_t x = range.begin(); x != range.end(); ++x) sum += f(x);
        return sum;
      },
      [](const glm::dvec3& a, const glm::dvec3& b) { return a + b; });
}

double largest(const glm::dvec3& v) { return std::max({v.x, v.y, v.z}); }
} // namespace

void FieldUpdateSettings::validate() const {
  if (lightSamples < 1)
    throw InputError("object in the field: " + std::to_string(lightSamples) + " light samples; at least 1 is needed");
  if (!(tolerance > 0.0) || !(tolerance < 1.0))
    throw InputError("object in the field: tolerance " + std::to_string(tolerance) + " must be in (0, 1)");
  if (maxIterations < 1)
    throw InputError("object in the field: " + std::to_string(maxIterations) + " iterations; at least 1 is needed");
}

double CoupledLedger::imbalance() const {
  const glm::dvec3 gap = emitted - absorbedByScene - absorbedByObject - escaped - unshot - quadrature;
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    if (emitted[c] > 0.0) worst = std::max(worst, std::abs(gap[c]) / emitted[c]);
  return worst;
}

nlohmann::json fieldUpdateJson(const FieldUpdate& update) {
  auto rgb = [](const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  const CoupledLedger& l = update.ledger;
  return {{"cut_rays", update.cutRays},
          {"object_crossings", update.objectHits},
          {"iterations", update.iterations},
          {"residual", update.residual},
          {"seconds", {{"cut", update.secondsCut}, {"direct", update.secondsDirect}, {"solve", update.secondsSolve}}},
          {"ledger",
           {{"emitted", rgb(l.emitted)}, {"absorbed_by_scene", rgb(l.absorbedByScene)},
            {"absorbed_by_object", rgb(l.absorbedByObject)}, {"escaped", rgb(l.escaped)}, {"unshot", rgb(l.unshot)},
            {"quadrature", rgb(l.quadrature)}, {"intercepted_by_object", rgb(l.interceptedByObject)}, {"imbalance", l.imbalance()}}}};
}

FieldCoupling::FieldCoupling(const ObjectShading& statics) : statics_(statics) {
  const LightField& field = statics.field();
  const Scene& scene = statics.staticScene();
  const std::size_t n = field.transport->sides();
  directApart_ = field.parameters.directSamples > 0;
  U_.resize(n);
  reflectance_.resize(n);
  emission_.resize(n);
  q_.resize(n);
  crossings_.resize(n);
  for (std::size_t x = 0; x < n; ++x) {
    emission_[x] = sideEmission(scene, field.elements, x);
    reflectance_[x] = sideReflectance(scene, field.elements, x);
    crossings_[x] = field.transport->crossings[x / 2];
    // The field's unknown as propagate() solved it.
    U_[x] = directApart_ ? field.solution.radiance[x] - emission_[x] : field.solution.radiance[x];
    q_[x] = directApart_ ? reflectance_[x] * field.solution.directIrradiance[x] / std::numbers::pi : emission_[x];
  }
  multiplyTransport(*field.transport, U_, GU_);
  half_ = HalfTransport(*field.transport);
  emittedPower_ = Emitters(scene).emittedPower();
}

// One placement's system over every side, static then the object's.
struct FieldCoupling::System {
  std::size_t S = 0, n = 0;               // static sides; all sides
  Field3 C, rho, q, U, emission, directReceived;
  Field3 diagonal;                        // C / rho where the row is solved for, else 0
  Field3 cutU;                            // Delta G U_static
  Field3 dU, GdU;                         // the change and G' times it
  Field3 escapes;
  Field3 directChange;                    // per static side
  Field3 coupledGU;                       // G' U, after the solve
};

FieldUpdate FieldCoupling::place(const DynamicObject& object, const FieldUpdateSettings& settings) const {
  settings.validate();
  FieldUpdate result;
  auto start = SteadyClock::now();
  const CutTransport cut = cutTransport(statics_.staticScene(), statics_.field(), object);
  result.cutRays = cut.cutRays;
  result.objectHits = cut.objectHits;
  result.secondsCut = secondsSince(start);

  start = SteadyClock::now();
  System system;
  directLight(object, settings, result.lighting, system.directChange);
  result.secondsDirect = secondsSince(start);

  start = SteadyClock::now();
  ProductBuffers buffers;
  assemble(object, cut, result.lighting, system, buffers);
  solve(system, cut, settings, result, buffers);
  result.ledger = ledger(system);
  result.changes = staticChanges(system, cut, buffers);
  objectLighting(system, cut, object, result.lighting);
  result.secondsSolve = secondsSince(start);
  return result;
}

void FieldCoupling::directLight(const DynamicObject& object, const FieldUpdateSettings& settings,
                                ObjectLighting& lighting, std::vector<glm::dvec3>& directChange) const {
  const std::size_t samples = object.sampleCount();
  lighting.mode = ObjectShadingMode::Full;
  lighting.directIrradiance.assign(2 * samples, glm::dvec3(0.0));
  directChange.assign(statics_.field().transport->sides(), glm::dvec3(0.0));
  if (!directApart_) return; // the field carries the emitters' light, and the object's shadow with it
  tbb::parallel_for(std::size_t(0), samples, [&](std::size_t s) {
    for (int side = 0; side < object.sides(); ++side) {
      const glm::dvec3 normal = side == Front ? object.sampleNormal(s) : -object.sampleNormal(s);
      lighting.directIrradiance[2 * s + std::size_t(side)] = statics_.directOnObject(
          object, object.samplePosition(s), normal, settings.lightSamples, hashMix(s, std::uint64_t(side)));
    }
  });
  lighting.irradiance = lighting.directIrradiance; // ObjectInfluence checks the layout only
  ObjectShadowSettings soft;
  soft.mode = ObjectShadowMode::Soft;
  soft.lightSamples = settings.lightSamples;
  directChange = ObjectInfluence(statics_, object, lighting, soft).elementChanges().directIrradiance;
}

// Per side: C, rho, q (with the new direct light), the static U and, on the
// object, U = q; and the residual's first part, Delta G U.
void FieldCoupling::assemble(const DynamicObject& object, const CutTransport& cut, const ObjectLighting& lighting,
                             System& s, ProductBuffers& buffers) const {
  const LightField& field = statics_.field();
  const ElementMesh& cells = object.cells();
  s.S = field.transport->sides();
  s.n = cut.sides();
  const std::size_t S = s.S, n = s.n;
  for (Field3* v : {&s.C, &s.rho, &s.q, &s.U, &s.emission, &s.directReceived, &s.diagonal, &s.cutU, &s.escapes})
    v->assign(n, glm::dvec3(0.0));
  for (std::size_t x = 0; x < S; ++x) {
    s.C[x] = glm::dvec3(crossings_[x]);
    s.rho[x] = reflectance_[x];
    s.q[x] = q_[x] + reflectance_[x] * s.directChange[x] / std::numbers::pi;
    s.U[x] = U_[x];
    s.emission[x] = emission_[x];
    if (directApart_)
      s.directReceived[x] = s.C[x] * (field.solution.directIrradiance[x] + s.directChange[x]) / std::numbers::pi;
  }
  for (std::uint32_t c = 0; c < cells.size(); ++c) {
    const Material& material = object.mesh().material(cells.parent(c));
    const auto corners = object.cellSamples(c);
    for (Side side : {Front, Back}) {
      const std::size_t x = cut.objectSide(c, side);
      glm::dvec3 direct(0.0);
      for (std::uint32_t sample : corners) direct += lighting.directIrradiance[2 * sample + side] / 3.0;
      s.C[x] = glm::dvec3(cut.objectCrossings[c]);
      // A closed object's inner sides see only each other and whatever
      // static surface pokes inside: dark absorbers, so that the links
      // between them can be left out (cut_rays.cpp).
      s.rho[x] = object.closed() && side == Back ? glm::dvec3(0.0) : material.reflectance;
      s.emission[x] = side == Front ? material.emission : glm::dvec3(0.0);
      s.q[x] = s.emission[x] + s.rho[x] * direct / std::numbers::pi;
      s.U[x] = s.q[x];
      s.directReceived[x] = s.C[x] * direct / std::numbers::pi;
    }
  }
  // Rows solved for: some reflectance, some crossing; the others keep U = q
  // (static ones their static U).
  for (std::size_t x = 0; x < n; ++x) {
    for (int k = 0; k < 3; ++k)
      if (s.rho[x][k] > 0.0 && s.C[x][k] > 0.0) s.diagonal[x][k] = s.C[x][k] / s.rho[x][k];
    const auto& G = *field.transport;
    s.escapes[x] = glm::dvec3(double(x < S ? G.escapes[x] : 0u) + double(cut.escapeChange[x]));
  }
  cut.addProduct(s.U, s.cutU, buffers);
}

// Conjugate gradients on (C / rho - G') dU = r / rho from dU = 0, with the
// residual of the static U under G' (the static solve's own residual left
// out, so that nothing changes where the object changes nothing). G' dU is
// kept as the solve goes (each step adds alpha G' p), so that the new G' U
// needs no product of its own.
void FieldCoupling::solve(System& s, const CutTransport& cut, const FieldUpdateSettings& settings, FieldUpdate& result,
                          ProductBuffers& buffers) const {
  const std::size_t S = s.S, n = s.n;
  Field3 r(n, glm::dvec3(0.0)), z(n), p(n, glm::dvec3(0.0)), Gp(n), Mp(n);
  for (std::size_t x = 0; x < n; ++x) {
    const glm::dvec3 residual = x < S ? s.C[x] * (s.q[x] - q_[x]) + s.rho[x] * s.cutU[x] : s.rho[x] * s.cutU[x];
    for (int k = 0; k < 3; ++k) r[x][k] = s.diagonal[x][k] > 0.0 ? residual[k] / s.rho[x][k] : 0.0;
  }
  s.dU.assign(n, glm::dvec3(0.0));
  s.GdU.assign(n, glm::dvec3(0.0));
  auto magnitude = [&](const Field3& v) {
    return largest(sumOver(n, [&](std::size_t x) { return glm::abs(v[x] * s.rho[x]); }));
  };
  const double first = magnitude(r);
  double current = first;
  glm::dvec3 rzPrevious(0.0);
  int iteration = 0;
  while (current > settings.tolerance * first && iteration < settings.maxIterations) {
    ++iteration;
    for (std::size_t x = 0; x < n; ++x)
      for (int k = 0; k < 3; ++k) z[x][k] = s.diagonal[x][k] > 0.0 ? r[x][k] / s.diagonal[x][k] : 0.0;
    const glm::dvec3 rz = sumOver(n, [&](std::size_t x) { return r[x] * z[x]; });
    for (std::size_t x = 0; x < n; ++x)
      for (int k = 0; k < 3; ++k) {
        const double beta = iteration > 1 && rzPrevious[k] > 0.0 ? rz[k] / rzPrevious[k] : 0.0;
        p[x][k] = z[x][k] + beta * p[x][k];
      }
    half_.multiply(p, Gp, buffers); // the static rows; object rows are zeroed
    std::fill(Gp.begin() + std::ptrdiff_t(S), Gp.end(), glm::dvec3(0.0));
    cut.addProduct(p, Gp, buffers);
    for (std::size_t x = 0; x < n; ++x)
      for (int k = 0; k < 3; ++k) Mp[x][k] = s.diagonal[x][k] > 0.0 ? s.diagonal[x][k] * p[x][k] - Gp[x][k] : 0.0;
    const glm::dvec3 pMp = sumOver(n, [&](std::size_t x) { return p[x] * Mp[x]; });
    glm::dvec3 alpha(0.0);
    for (int k = 0; k < 3; ++k) alpha[k] = pMp[k] > 0.0 ? rz[k] / pMp[k] : 0.0;
    for (std::size_t x = 0; x < n; ++x) {
      s.dU[x] += alpha * p[x];
      s.GdU[x] += alpha * Gp[x];
      r[x] -= alpha * Mp[x];
    }
    rzPrevious = rz;
    current = magnitude(r);
  }
  result.iterations = iteration;
  result.residual = first > 0.0 ? current / first : 0.0;
  // G' U as the static G U plus what changed, G' dU + Delta G U_static:
  // exactly zero where nothing changed.
  s.coupledGU.resize(n);
  for (std::size_t x = 0; x < n; ++x) {
    s.U[x] += s.dU[x];
    s.coupledGU[x] = (x < S ? GU_[x] : glm::dvec3(0.0)) + s.GdU[x] + s.cutU[x];
  }
}

// The ledger over every side (propagation.cpp's account(), with the object).
CoupledLedger FieldCoupling::ledger(const System& s) const {
  const std::size_t S = s.S, n = s.n;
  const double flux = statics_.field().transport->fluxPerRay;
  CoupledLedger ledger;
  auto absorbedAt = [&](std::size_t x) { return (1.0 - s.rho[x]) * (s.coupledGU[x] + s.directReceived[x]); };
  ledger.absorbedByScene = flux * sumOver(S, absorbedAt);
  ledger.absorbedByObject = flux * sumOver(n - S, [&](std::size_t o) { return absorbedAt(S + o); });
  ledger.interceptedByObject =
      flux * sumOver(n - S, [&](std::size_t o) { return s.coupledGU[S + o] + s.directReceived[S + o]; });
  ledger.unshot = flux * sumOver(n, [&](std::size_t x) {
    const bool fixed = x < S && !(crossings_[x] > 0.0);
    return fixed ? glm::dvec3(0.0) : s.C[x] * s.q[x] + s.rho[x] * s.coupledGU[x] - s.C[x] * s.U[x];
  });
  const glm::dvec3 escapedAlongRays = flux * sumOver(n, [&](std::size_t x) { return s.escapes[x] * s.U[x]; });
  if (directApart_) {
    // The emitters' power, of which what reached no side escaped; the
    // object's own emission enters the field as a source.
    const glm::dvec3 objectEmission =
        flux * sumOver(n - S, [&](std::size_t o) { return s.C[S + o] * s.emission[S + o]; });
    const glm::dvec3 received = flux * sumOver(n, [&](std::size_t x) { return s.directReceived[x]; });
    // The static emitters' light on the rays leaving the scene from them (U
    // is their reflected part only; the object's U holds its emission).
    const glm::dvec3 escapedEmission = flux * sumOver(S, [&](std::size_t x) { return s.escapes[x] * s.emission[x]; });
    ledger.emitted = emittedPower_ + objectEmission;
    ledger.escaped = escapedAlongRays + escapedEmission;
    ledger.quadrature = emittedPower_ - escapedEmission - received;
  } else {
    ledger.emitted = flux * sumOver(n, [&](std::size_t x) { return s.C[x] * s.q[x]; });
    ledger.escaped = escapedAlongRays;
  }
  return ledger;
}

// The static sides' changes, as the renderer reads them.
ElementChanges FieldCoupling::staticChanges(const System& s, const CutTransport& cut,
                                            ProductBuffers& buffers) const {
  const std::size_t S = s.S;
  ElementChanges changes;
  changes.directIrradiance = s.directChange;
  changes.indirectIrradiance.assign(S, glm::dvec3(0.0));
  changes.radiance.assign(S, glm::dvec3(0.0));
  for (std::size_t x = 0; x < S; ++x) {
    if (crossings_[x] > 0.0) {
      changes.indirectIrradiance[x] = std::numbers::pi * (s.GdU[x] + s.cutU[x]) / crossings_[x];
      changes.radiance[x] = s.dU[x];
    } else {
      changes.radiance[x] = reflectance_[x] * s.directChange[x] / std::numbers::pi;
    }
    (changes.radiance[x] != glm::dvec3(0.0) ? changes.evaluated : changes.skipped) += 1;
  }
  if (!directApart_) {
    // The field carries the emitters' light too: split the change as the
    // static solution splits it, direct = pi (G' Le) / C.
    Field3 cutLe(s.n, glm::dvec3(0.0));
    cut.addProduct(s.emission, cutLe, buffers);
    for (std::size_t x = 0; x < S; ++x)
      if (crossings_[x] > 0.0) {
        changes.directIrradiance[x] = std::numbers::pi * cutLe[x] / crossings_[x];
        changes.indirectIrradiance[x] -= changes.directIrradiance[x];
      }
  }
  return changes;
}

// The object's light at its samples: the exact direct light plus the
// field's, pooled over the cells around each sample (crossings added, so that
// cells smaller than the ray spacing lean on their neighbours).
void FieldCoupling::objectLighting(const System& s, const CutTransport& cut, const DynamicObject& object,
                                   ObjectLighting& lighting) const {
  const ElementMesh& cells = object.cells();
  const std::size_t samples = object.sampleCount();
  Field3 arriving(2 * samples, glm::dvec3(0.0)), emitted(2 * samples, glm::dvec3(0.0));
  std::vector<double> pooled(2 * samples, 0.0), area(2 * samples, 0.0);
  for (std::uint32_t c = 0; c < cells.size(); ++c) {
    const Material& material = object.mesh().material(cells.parent(c));
    for (std::uint32_t sample : object.cellSamples(c))
      for (Side side : {Front, Back}) {
        const std::size_t x = cut.objectSide(c, side), k = 2 * sample + side;
        arriving[k] += s.coupledGU[x];
        pooled[k] += s.C[x].x;
        area[k] += object.cellArea(c);
        if (side == Front) emitted[k] += object.cellArea(c) * material.emission;
      }
  }
  lighting.irradiance.assign(2 * samples, glm::dvec3(0.0));
  lighting.radiance.assign(2 * samples, glm::dvec3(0.0));
  for (std::size_t k = 0; k < 2 * samples; ++k) {
    if (int(k % 2) >= object.sides()) continue;
    const glm::dvec3 indirect = pooled[k] > 0.0 ? std::numbers::pi * arriving[k] / pooled[k] : glm::dvec3(0.0);
    lighting.irradiance[k] = lighting.directIrradiance[k] + indirect;
    const glm::dvec3 le = area[k] > 0.0 ? emitted[k] / area[k] : glm::dvec3(0.0);
    lighting.radiance[k] = le + object.sampleReflectance(k / 2) / std::numbers::pi * lighting.irradiance[k];
  }
}

} // namespace vlf
