#include "field/propagation.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>

namespace vlf {

double LedgerEntry::imbalance() const {
  const glm::dvec3 gap = emitted - absorbed - escaped - unshot - quadrature;
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    if (emitted[c] > 0.0) worst = std::max(worst, std::abs(gap[c]) / emitted[c]);
  return worst;
}

glm::dvec3 sideEmission(const Scene& scene, const ElementMesh& elements, std::size_t side) {
  return side % 2 == Front ? scene.material(elements.parent(side / 2)).emission : glm::dvec3(0.0);
}

glm::dvec3 sideReflectance(const Scene& scene, const ElementMesh& elements, std::size_t side) {
  return scene.material(elements.parent(side / 2)).reflectance;
}

void multiplyTransport(const TransportMatrix& T, const std::vector<glm::dvec3>& x, std::vector<glm::dvec3>& y) {
  y.resize(T.sides());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, T.sides(), 256), [&](const tbb::blocked_range<std::size_t>& rows) {
    for (std::size_t r = rows.begin(); r != rows.end(); ++r) {
      glm::dvec3 sum(0.0);
      for (std::uint64_t k = T.rowStart[r]; k < T.rowStart[r + 1]; ++k) sum += double(T.count[k]) * x[T.column[k]];
      y[r] = sum;
    }
  });
}

namespace {

using Field3 = std::vector<glm::dvec3>;
static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));

// y = G x over every row: across ranks, each multiplies its own rows and the
// rows are then copied between them, so every y is the one-process y.
class Product {
public:
  Product(const TransportMatrix& T, Communicator& communicator)
      : T_(T), communicator_(communicator), parts_(parts(T.sides(), communicator.size(), 3)) {}
  void operator()(const Field3& x, Field3& y) const {
    multiplyTransport(T_, x, y);
    communicator_.share(std::span(reinterpret_cast<double*>(y.data()), 3 * y.size()), parts_);
  }

private:
  const TransportMatrix& T_;
  Communicator& communicator_;
  std::vector<std::size_t> parts_;
};

glm::dvec3 dot3(const Field3& a, const Field3& b) {
  glm::dvec3 sum(0.0);
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

// The system per side x and channel: the unknown U solves C U = C q + rho G U,
// q = Le with the field carrying everything, q = rho E_direct / pi with the
// first bounce sampled apart. It is solved as M U = b, b = C q / rho and
// M = C / rho - G, on the unknowns (sides that reflect and that rays reach),
// preconditioned by M's diagonal C / rho.
struct System {
  Field3 emission, reflectance, q, source, directReceived, diagonal, unknown;
};

// Ledger of the field's unknown U (B, or the reflected part R), given GU = G U.
// source = C q (q = Le, or rho E_direct / pi); received adds the direct light.
LedgerEntry account(int iteration, const TransportMatrix& T, const System& s, const Field3& U, const Field3& GU,
                    const DirectLight* direct) {
  LedgerEntry e;
  e.iteration = iteration;
  glm::dvec3 residualMagnitude(0.0), received(0.0), fieldSource(0.0), escapedEmission(0.0);
  for (std::size_t x = 0; x < T.sides(); ++x) {
    const double C = T.crossings[x / 2];
    const glm::dvec3 residual = s.source[x] + s.reflectance[x] * GU[x] - C * U[x];
    fieldSource += s.source[x];
    received += s.directReceived[x];
    e.absorbed += (1.0 - s.reflectance[x]) * (GU[x] + s.directReceived[x]);
    e.escaped += double(T.escapes[x]) * U[x];
    escapedEmission += double(T.escapes[x]) * s.emission[x];
    e.unshot += residual;
    residualMagnitude += glm::abs(residual);
  }
  // Field only: the emitters' light enters as the source. Sampled direct: it
  // arrives as directReceived; the emitters' light on the rays that leave
  // the scene from an emitter escaped (U is then only the reflected part),
  // and the rest of what directReceived misses is the quadrature term.
  e.emitted = direct ? direct->emittedPower / T.fluxPerRay : fieldSource;
  if (direct) {
    e.escaped += escapedEmission;
    e.quadrature = e.emitted - escapedEmission - received;
  }
  for (int c = 0; c < 3; ++c)
    if (e.emitted[c] > 0.0) e.residual = std::max(e.residual, residualMagnitude[c] / e.emitted[c]);
  e.emitted *= T.fluxPerRay;
  e.absorbed *= T.fluxPerRay;
  e.escaped *= T.fluxPerRay;
  e.unshot *= T.fluxPerRay;
  e.quadrature *= T.fluxPerRay;
  return e;
}

System setUpSystem(const Scene& scene, const ElementMesh& elements, const TransportMatrix& T,
                   const DirectLight* direct) {
  const std::size_t n = T.sides();
  System s{Field3(n), Field3(n), Field3(n), Field3(n), Field3(n, glm::dvec3(0.0)), Field3(n, glm::dvec3(0.0)),
           Field3(n, glm::dvec3(0.0))};
  for (std::size_t x = 0; x < n; ++x) {
    s.emission[x] = sideEmission(scene, elements, x);
    s.reflectance[x] = sideReflectance(scene, elements, x);
    const double C = T.crossings[x / 2];
    if (direct) {
      s.q[x] = s.reflectance[x] * direct->irradiance[x] / std::numbers::pi;
      s.directReceived[x] = C * direct->irradiance[x] / std::numbers::pi;
    } else {
      s.q[x] = s.emission[x];
    }
    s.source[x] = C * s.q[x];
    for (int c = 0; c < 3; ++c) {
      // A side that reflects nothing, or that no ray reaches, keeps U = q.
      if (s.reflectance[x][c] > 0.0 && C > 0.0) {
        s.unknown[x][c] = 1.0;
        s.diagonal[x][c] = C / s.reflectance[x][c];
      }
    }
  }
  return s;
}

// Preconditioned conjugate gradients from U = q until the ledger's residual
// is within tolerance; U and GU = G U on return, one ledger entry per
// iteration in `result`.
void conjugateGradients(const TransportMatrix& T, const Product& multiply, const System& s,
                        const PropagationOptions& options, const DirectLight* direct, Field3& U, Field3& GU,
                        Radiosity& result) {
  const std::size_t n = T.sides();
  Field3 Gp, r(n), z(n), p(n, glm::dvec3(0.0)), Mp(n);
  U = s.q;
  multiply(U, GU);
  for (std::size_t x = 0; x < n; ++x)
    for (int c = 0; c < 3; ++c)
      r[x][c] = s.unknown[x][c] > 0.0 ? s.source[x][c] / s.reflectance[x][c] - s.diagonal[x][c] * U[x][c] + GU[x][c]
                                      : 0.0;
  result.ledger.push_back(account(0, T, s, U, GU, direct));

  // The residual falls about geometrically: its decades down to the
  // tolerance measure the way to go.
  const auto decadesLeft = [&] {
    const double residual = result.ledger.back().residual;
    return residual > options.tolerance ? std::size_t(std::ceil(std::log10(residual / options.tolerance))) : 0;
  };
  const std::size_t decades = decadesLeft();
  Progress progress("propagating", std::max<std::size_t>(decades, 1), "decades of residual", options.quiet,
                    options.observer);
  glm::dvec3 rz(0.0), rzPrevious(0.0);
  int iteration = 0;
  while (result.ledger.back().residual > options.tolerance && iteration < options.maxIterations) {
    ++iteration;
    for (std::size_t x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) z[x][c] = s.unknown[x][c] > 0.0 ? r[x][c] / s.diagonal[x][c] : 0.0;
    rz = dot3(r, z);
    for (std::size_t x = 0; x < n; ++x)
      for (int c = 0; c < 3; ++c) {
        const double beta = iteration > 1 && rzPrevious[c] > 0.0 ? rz[c] / rzPrevious[c] : 0.0;
        p[x][c] = z[x][c] + beta * p[x][c];
      }
    multiply(p, Gp);
    for (std::size_t x = 0; x < n; ++x) Mp[x] = s.unknown[x] * (s.diagonal[x] * p[x] - Gp[x]);
    const glm::dvec3 pMp = dot3(p, Mp);
    glm::dvec3 alpha(0.0);
    for (int c = 0; c < 3; ++c) alpha[c] = pMp[c] > 0.0 ? rz[c] / pMp[c] : 0.0;
    for (std::size_t x = 0; x < n; ++x) {
      U[x] += alpha * p[x];
      r[x] -= alpha * Mp[x];
      GU[x] += alpha * Gp[x];
    }
    rzPrevious = rz;
    const std::size_t before = decadesLeft();
    result.ledger.push_back(account(iteration, T, s, U, GU, direct));
    if (const std::size_t after = decadesLeft(); after < before) progress.advance(before - after);
  }
  progress.finish();
  result.iterations = iteration;
}

// Radiance and irradiance per side from the solution U and GU = G U.
void writeSolution(const TransportMatrix& T, const Product& multiply, const System& s, const Field3& U,
                   const Field3& GU, const DirectLight* direct, Radiosity& result) {
  const std::size_t n = T.sides();
  result.radiance.resize(n);
  result.irradiance.resize(n);
  result.directIrradiance.resize(n);
  Field3 GLe;
  if (!direct) multiply(s.emission, GLe);
  for (std::size_t x = 0; x < n; ++x) {
    const double C = T.crossings[x / 2];
    const glm::dvec3 fieldIrradiance = C > 0.0 ? std::numbers::pi * GU[x] / C : glm::dvec3(0.0);
    if (direct) {
      result.directIrradiance[x] = direct->irradiance[x];
      result.irradiance[x] = direct->irradiance[x] + fieldIrradiance;
      result.radiance[x] = s.emission[x] + U[x];
    } else {
      result.directIrradiance[x] = C > 0.0 ? std::numbers::pi * GLe[x] / C : glm::dvec3(0.0);
      result.irradiance[x] = fieldIrradiance;
      result.radiance[x] = U[x];
    }
  }
}

} // namespace

Radiosity propagate(const Scene& scene, const ElementMesh& elements, const TransportMatrix& T,
                    const PropagationOptions& options, const DirectLight* direct, Communicator& communicator) {
  const System system = setUpSystem(scene, elements, T, direct);
  const Product multiply(T, communicator);
  Radiosity result;
  Field3 U, GU;
  conjugateGradients(T, multiply, system, options, direct, U, GU, result);
  // G U afresh: the running product gathers rounding over the iterations.
  multiply(U, GU);
  result.ledger.back() = account(result.iterations, T, system, U, GU, direct);
  result.converged = result.ledger.back().residual <= options.tolerance;
  writeSolution(T, multiply, system, U, GU, direct, result);
  return result;
}

} // namespace vlf
