#include "field/directions.h"

// References are to Gorski et al. 2005, ApJ 622, 759, Section 4, for a ring
// scheme set of parameter nside = Ns, with k = 0, 1, ... counting the centres
// of a ring eastwards:
//   polar caps, rings i = 1 .. Ns - 1 from the nearer pole, 4 i centres each:
//     z = +-(1 - i^2 / (3 Ns^2)),    phi = pi / (2 i) (k + 1/2)
//   equatorial belt, rings i = Ns .. 3 Ns from the north pole, 4 Ns each:
//     z = 4/3 - 2 i / (3 Ns),        phi = pi / (2 Ns) (k + s/2),  s = (i - Ns + 1) mod 2
//   pixel edges: cos theta = a +- b phi in the belt; cos theta = a + b / phi_t^2
//     or a + b / (pi/2 - phi_t)^2 in the caps, phi_t = phi mod pi/2.
// k = 0 is the centre of least phi >= 0 in every ring, as in the ring
// numbering of the HEALPix software (base pixel 4 of nside 1 lies on +x).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vlf {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A direction in the spherical terms the maps need, accurate for any scale of
// d and near the poles (where 1 - |z| would cancel).
struct Spherical {
  glm::dvec3 v;  // d scaled so that its largest component is +-1: the squares
                 // below neither overflow nor all underflow
  double length; // |v|
  double z;      // cos theta
  double phi;    // in [0, 2 pi]; 2 pi only by rounding of a tiny negative angle

  // 1 - |z| = (|v|^2 - v.z^2) / (|v| (|v| + |v.z|)), free of cancellation.
  double oneMinusAbsZ() const { return (v.x * v.x + v.y * v.y) / (length * (length + std::abs(v.z))); }
  double theta() const { return std::atan2(std::sqrt(v.x * v.x + v.y * v.y), v.z); }
};

Spherical toSpherical(const glm::dvec3& d) {
  const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || largest == 0.0)
    return {{0.0, 0.0, 1.0}, 1.0, 1.0, 0.0};
  const glm::dvec3 v = d / largest;
  const double length = glm::length(v);
  double phi = std::atan2(v.y, v.x);
  if (phi < 0.0)
    phi += kTwoPi;
  return {v, length, v.z / length, phi};
}

std::int64_t floorToInt(double x) { return static_cast<std::int64_t>(std::floor(x)); }

// The north cap ring r holding pixel m (from the pole): the ring starts are
// 2 r (r - 1), so (2r - 1)^2 <= 1 + 2m < (2r + 1)^2. The double square root is
// exact in floor for 1 + 2m < 2^52, which kMaxNside guarantees.
std::int64_t capRing(std::int64_t m) {
  const auto root = static_cast<std::int64_t>(std::sqrt(static_cast<double>(1 + 2 * m)));
  return (1 + root) / 2;
}

} // namespace

DirectionSet::DirectionSet(int nside) : nside_(nside) {
  if (nside < 1 || nside > kMaxNside)
    throw std::invalid_argument("DirectionSet: nside must be in [1, " + std::to_string(kMaxNside) +
                                "], got " + std::to_string(nside));
  const std::int64_t ns = nside;
  const std::int64_t lastRing = 4 * ns; // the south pole entry
  rings_.resize(static_cast<std::size_t>(lastRing + 1));
  directions_.reserve(static_cast<std::size_t>(12 * ns * ns));
  rings_[0] = {0, 0, 0.0, 0.0};
  for (std::int64_t r = 1; r < lastRing; ++r) {
    const std::int64_t fromPole = std::min(r, lastRing - r);
    double z, sinTheta, shift;
    if (fromPole < ns) {
      // Polar cap: 1 - |z| = i^2 / (3 Ns^2) exactly as a ratio, phi = pi/(2i)(k + 1/2).
      const double oneMinusAbsZ =
          static_cast<double>(fromPole * fromPole) / static_cast<double>(3 * ns * ns);
      z = r < ns ? 1.0 - oneMinusAbsZ : oneMinusAbsZ - 1.0;
      sinTheta = std::sqrt(oneMinusAbsZ * (2.0 - oneMinusAbsZ));
      shift = 0.5;
    } else {
      // Equatorial belt: z = 4/3 - 2i/(3 Ns) = 2 (2 Ns - i) / (3 Ns), an exact
      // integer numerator so that rings r and 4 Ns - r get exactly opposite z;
      // phi = pi/(2 Ns)(k + s/2).
      z = static_cast<double>(2 * (2 * ns - r)) / static_cast<double>(3 * ns);
      sinTheta = std::sqrt((1.0 - z) * (1.0 + z));
      shift = 0.5 * static_cast<double>((r - ns + 1) % 2);
    }
    const std::int64_t count = 4 * std::min(fromPole, ns);
    rings_[static_cast<std::size_t>(r)] = {directions_.size(), count, shift, std::atan2(sinTheta, z)};
    for (std::int64_t k = 0; k < count; ++k) {
      const double phi = (static_cast<double>(k) + shift) * kTwoPi / static_cast<double>(count);
      directions_.emplace_back(sinTheta * std::cos(phi), sinTheta * std::sin(phi), z);
    }
  }
  rings_[static_cast<std::size_t>(lastRing)] = {directions_.size(), 0, 0.0, kPi};
  pairOf_.resize(directions_.size());
  for (std::size_t p = 0; p < pairCount(); ++p) {
    const std::size_t d = pairDirection(p);
    pairOf_[d] = pairOf_[antipode(d)] = static_cast<std::uint32_t>(p);
  }
}

DirectionSet DirectionSet::withCount(std::size_t count) {
  const std::uint64_t kMax = kMaxNside;
  const std::uint64_t wanted = std::min<std::uint64_t>(count, 12 * kMax * kMax);
  auto total = [](std::uint64_t ns) { return 12 * ns * ns; };
  // A first guess from the square root, off by at most one either way.
  std::uint64_t ns = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::sqrt(static_cast<double>(wanted) / 12.0)));
  if (total(ns + 1) <= wanted)
    ++ns;
  else if (ns > 1 && total(ns) > wanted)
    --ns;
  // Now total(ns) <= wanted < total(ns + 1), or ns == 1 and wanted < 12.
  if (wanted > total(ns) && total(ns + 1) - wanted < wanted - total(ns))
    ++ns;
  return DirectionSet(static_cast<int>(std::min(ns, kMax)));
}

std::array<std::int64_t, 2> DirectionSet::ringOf(std::size_t i) const {
  const std::int64_t ns = nside_;
  const std::int64_t total = 12 * ns * ns;
  const std::int64_t cap = 2 * ns * (ns - 1); // pixels in one polar cap
  const auto p = static_cast<std::int64_t>(i);
  std::int64_t r;
  if (p < cap)
    r = capRing(p);
  else if (p < total - cap)
    r = ns + (p - cap) / (4 * ns); // 4 Ns pixels per belt ring, from ring Ns
  else
    r = 4 * ns - capRing(total - 1 - p); // the south cap mirrors the north one
  return {r, p - static_cast<std::int64_t>(rings_[static_cast<std::size_t>(r)].start)};
}

std::size_t DirectionSet::antipode(std::size_t i) const {
  // -d has z -> -z, the mirror ring 4 Ns - r, with the same count and shift
  // (s of rings r and 4 Ns - r differ by 2 Ns - 2 r, even), and phi -> phi + pi,
  // half a ring on.
  const auto [r, k] = ringOf(i);
  const Ring& mirror = rings_[static_cast<std::size_t>(4 * nside_ - r)];
  return mirror.start + static_cast<std::size_t>((k + mirror.count / 2) % mirror.count);
}

std::size_t DirectionSet::nearest(const glm::dvec3& d) const {
  const Spherical sph = toSpherical(d);
  const std::int64_t ns = nside_;
  const double n = ns;
  const double tt = sph.phi * (2.0 / kPi); // phi in quadrants, [0, 4]
  if (std::abs(sph.z) <= 2.0 / 3.0) {
    // Equatorial belt. The edges cos theta = a +- b phi are the lines of
    // constant u = Ns (1/2 + tt) - (3/4) Ns z and v = Ns (1/2 + tt) + (3/4) Ns z;
    // centres sit at half-integer (u, v), so the cell is (floor u, floor v).
    const double a = n * (0.5 + tt);
    const double b = 0.75 * n * sph.z;
    const std::int64_t ju = floorToInt(a - b);
    // v - u = (3/2) Ns z lies in [-Ns, Ns]; keep it so where rounding at
    // |z| = 2/3 could push it a cell further.
    const std::int64_t jv = std::clamp(floorToInt(a + b), ju - ns, ju + ns);
    // From z = 4/3 - 2i/(3 Ns): i = 2 Ns - (v - u).
    const std::int64_t r = 2 * ns + ju - jv;
    const std::int64_t s = (r - ns + 1) % 2;
    // u + v = 2 Ns tt + Ns, and at a centre Ns tt = k + s/2: k = (u + v - Ns - s) / 2
    // with u + v = ju + jv + 1. The numerator is even (s = Ns + ju - jv + 1 mod 2
    // makes it 2 jv - 2 Ns mod 2) and not negative (u, v >= 0 and u + v >= Ns
    // give ju + jv >= Ns - 1).
    std::int64_t k = (ju + jv + 1 - ns - s) / 2;
    if (k == 4 * ns) // the cell of k = 0 seen from phi just below 2 pi
      k = 0;
    return rings_[static_cast<std::size_t>(r)].start + static_cast<std::size_t>(k);
  }
  // Polar cap. From 1 - |z| = i^2 / (3 Ns^2), rho = Ns sqrt(3 (1 - |z|)) is
  // the continuous ring number. In quadrant q with tp = tt - q in [0, 1), the
  // edges cos theta = a + b / phi_t^2 and a + b / (pi/2 - phi_t)^2 are the
  // curves of constant tp rho and (1 - tp) rho; a centre of ring i has
  // tp = (j' - 1/2) / i, j' = 1 .. i, so there (tp rho, (1 - tp) rho) =
  // (j' - 1/2, i - j' + 1/2): ring i = floor(tp rho) + floor((1 - tp) rho) + 1.
  const double rho = n * std::sqrt(3.0 * sph.oneMinusAbsZ());
  const double tp = tt - std::floor(tt);
  const std::int64_t fromPole =
      std::min(floorToInt(tp * rho) + floorToInt((1.0 - tp) * rho) + 1, ns); // rho < Ns but for rounding
  // phi = pi/(2i)(k + 1/2): the cell spans tt in [k / i, (k + 1) / i).
  std::int64_t k = floorToInt(tt * static_cast<double>(fromPole));
  if (k >= 4 * fromPole) // tt rounded to 4
    k -= 4 * fromPole;
  const std::int64_t r = sph.z > 0.0 ? fromPole : 4 * ns - fromPole;
  return rings_[static_cast<std::size_t>(r)].start + static_cast<std::size_t>(k);
}

DirectionSet::Bracket DirectionSet::bracket(const Ring& ring, double phi) const {
  // Centres at phi = (k + shift) 2 pi / count: t is phi in those units from centre 0.
  const double t = phi * static_cast<double>(ring.count) / kTwoPi - ring.shift;
  const double below = std::floor(t);
  std::int64_t k = static_cast<std::int64_t>(below); // in [-1, count] as phi is in [0, 2 pi]
  if (k < 0)
    k += ring.count;
  else if (k >= ring.count)
    k -= ring.count;
  const std::int64_t next = k + 1 == ring.count ? 0 : k + 1;
  return {ring.start + static_cast<std::size_t>(k), ring.start + static_cast<std::size_t>(next),
          t - below};
}

std::array<DirectionSet::Weight, 4> DirectionSet::interpolation(const glm::dvec3& d) const {
  const Spherical sph = toSpherical(d);
  const std::int64_t ns = nside_;
  const double n = ns;
  const std::int64_t lastRing = 4 * ns;
  // The continuous ring number (exactly r on ring r, by the ring latitudes
  // above) picks the rings r and r + 1 bracketing theta; 0 and 4 Ns are the poles.
  double ringNumber;
  if (sph.z > 2.0 / 3.0)
    ringNumber = n * std::sqrt(3.0 * sph.oneMinusAbsZ());
  else if (sph.z < -2.0 / 3.0)
    ringNumber = 4.0 * n - n * std::sqrt(3.0 * sph.oneMinusAbsZ());
  else
    ringNumber = n * (2.0 - 1.5 * sph.z);
  const std::int64_t above = std::clamp<std::int64_t>(floorToInt(ringNumber), 0, lastRing - 1);
  const Ring& north = rings_[static_cast<std::size_t>(above)];
  const Ring& south = rings_[static_cast<std::size_t>(above + 1)];
  // Linear in theta between the rings; clamped since the ring choice and the
  // stored ring theta can disagree by rounding at a ring.
  const double theta = sph.theta();
  const double wSouth = std::clamp((theta - north.theta) / (south.theta - north.theta), 0.0, 1.0);
  const double wNorth = 1.0 - wSouth;

  if (above == 0 || above + 1 == lastRing) {
    // Between a pole and the 4 centres of its nearest ring: the pole takes the
    // mean of the ring, so the weights tend to 1/4 each at the pole whatever phi.
    const bool northPole = above == 0;
    const Ring& ring = northPole ? south : north;
    const double wRing = northPole ? wSouth : wNorth;
    const Bracket b = bracket(ring, sph.phi);
    const double pole = 0.25 * (1.0 - wRing);
    auto opposite = [&](std::size_t i) { return ring.start + (i - ring.start + 2) % 4; };
    return {{{b.first, wRing * (1.0 - b.weightSecond) + pole},
             {b.second, wRing * b.weightSecond + pole},
             {opposite(b.first), pole},
             {opposite(b.second), pole}}};
  }
  const Bracket bn = bracket(north, sph.phi);
  const Bracket bs = bracket(south, sph.phi);
  return {{{bn.first, wNorth * (1.0 - bn.weightSecond)},
           {bn.second, wNorth * bn.weightSecond},
           {bs.first, wSouth * (1.0 - bs.weightSecond)},
           {bs.second, wSouth * bs.weightSecond}}};
}

} // namespace vlf
