#pragma once
// Diffuse propagation along the subfields to convergence.
// (Written for the field-only case; the sampled-direct case replaces Le by
// the reflected direct light, see propagate().)
//
// For an element side x with reflectance rho_x, emission Le_x (front only),
// crossing count C_x and couplings G_xy (transport.h), the radiance B solves
//     C_x B_x = C_x Le_x + rho_x (G B)_x,
// i.e. B = Le + rho/pi * E with the irradiance E_x = pi (G B)_x / C_x: the flux
// received, (G B)_x a Omega, over the discrete projected area C_x a Omega / pi.
// Dividing by rho_x makes the system symmetric positive definite,
//     (C_x / rho_x) B_x - (G B)_x = C_x Le_x / rho_x,
// so it is solved by Jacobi-preconditioned conjugate gradients: iterations grow
// like sqrt(1 / (1 - rho)) rather than 1 / (1 - rho), which keeps albedo 0.999
// in bounded time.
#include "field/communicator.h"
#include "geometry/elements.h"
#include "util/progress.h"
#include "geometry/scene.h"
#include "field/transport.h"

#include <glm/glm.hpp>

#include <vector>

namespace vlf {

// Power in scene units^2 * radiance * sr (watts when radiance is W/m^2/sr and
// lengths are metres), per colour channel.
struct LedgerEntry {
  int iteration = 0;
  glm::dvec3 emitted{0.0};  // by the emitters into the field
  glm::dvec3 absorbed{0.0}; // by the surfaces, (1 - rho) times what they receive
  glm::dvec3 escaped{0.0};  // out of the scene to the black background
  glm::dvec3 unshot{0.0};   // received and not yet re-emitted: the signed residual power
  // With the direct light sampled apart: the emitters' power less what
  // escapes along the rays from them and less the direct light the surfaces
  // receive as the field counts it (per side C E / pi rays' worth, a
  // quadrature of the emitted power by the direct-light points and the
  // crossing counts). Signed, a discretisation error, not a leak: so that a
  // closed scene's `escaped` is what really leaves it.
  glm::dvec3 quadrature{0.0};
  double residual = 0.0;    // max over channels of sum |residual power| / emitted
  // emitted - absorbed - escaped - unshot - quadrature, relative to emitted (max over channels)
  double imbalance() const;
  // Member by member, so that a member added later is compared too.
  bool operator==(const LedgerEntry&) const = default;
};

struct PropagationOptions {
  double tolerance = 1e-4; // stop when the residual power is below this fraction of the emitted power
  int maxIterations = 5000;
  // Progress by decades of the residual's fall to the tolerance.
  bool quiet = true;
  Progress::Observer observer = {};
};

// The first bounce computed apart from the field (light_field.cpp samples it
// with shadow rays): per element side, the irradiance straight from the emitters.
struct DirectLight {
  std::vector<glm::dvec3> irradiance;
  glm::dvec3 emittedPower{0.0}; // pi * area * Le over the emitters
};

struct Radiosity {
  std::vector<glm::dvec3> radiance;         // per element side: B
  std::vector<glm::dvec3> irradiance;       // per element side: E = pi (G B) / C
  std::vector<glm::dvec3> directIrradiance; // per element side: the part straight from the emitters, pi (G Le) / C
  std::vector<LedgerEntry> ledger;          // one entry per iteration, the first for the emission alone
  int iterations = 0;
  bool converged = false;
};

// Per side: emitted radiance (front only) and reflectance (both sides).
glm::dvec3 sideEmission(const Scene& scene, const ElementMesh& elements, std::size_t side);
glm::dvec3 sideReflectance(const Scene& scene, const ElementMesh& elements, std::size_t side);

// y = G x over element sides; rows in parallel, each summed in a fixed order.
void multiplyTransport(const TransportMatrix& T, const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& y);

// Without `direct`, the field carries everything, the emitters' light included
// (the original method). With it, the field carries only what the surfaces
// reflect: C_x R_x = rho_x (C_x E_direct,x / pi + (G R)_x), B = Le + R.
// Across ranks, each passes its part of the transport's rows
// (assembleTransport) and gets the whole solution, the same at every rank.
Radiosity propagate(const Scene& scene, const ElementMesh& elements, const TransportMatrix& transport,
                    const PropagationOptions& options, const DirectLight* direct = nullptr,
                    Communicator& communicator = oneProcess());

} // namespace vlf
