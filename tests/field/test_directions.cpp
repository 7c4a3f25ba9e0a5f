#include "field/directions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace vlf {
namespace {

constexpr double kPi = std::numbers::pi;
const std::vector<int> kNsides = {1, 2, 3, 8, 29};

// `check` of the direction set of each of `nsides`, with its nside in the
// trace; stops at the first fatal failure, as an ASSERT in a loop would.
template <typename Check> void forEachNside(const std::vector<int>& nsides, Check check) {
  for (int nside : nsides) {
    SCOPED_TRACE("nside " + std::to_string(nside));
    check(DirectionSet(nside));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

double angleBetween(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

glm::dvec3 fromAngles(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// An azimuth uniform in [0, 2 pi).
double randomPhi(std::mt19937_64& rng) { return std::uniform_real_distribution<double>(0.0, 2.0 * kPi)(rng); }

// Uniform on the sphere: z and phi uniform (Archimedes).
glm::dvec3 randomDirection(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> z(-1.0, 1.0);
  return fromAngles(std::acos(z(rng)), randomPhi(rng));
}

// One value a direction, uniform in [0, 1): data in which a jump in any
// interpolation weight shows.
std::vector<double> randomValues(const DirectionSet& set, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> value(0.0, 1.0);
  std::vector<double> values(set.size());
  for (double& v : values)
    v = value(rng);
  return values;
}

// d turned by `angle` towards a random direction perpendicular to it.
glm::dvec3 nudge(const glm::dvec3& d, double angle, std::mt19937_64& rng) {
  glm::dvec3 t = glm::cross(d, randomDirection(rng));
  t /= glm::length(t);
  return std::cos(angle) * d + std::sin(angle) * t;
}

// Colatitude of the continuous ring number r in [0, 4 nside], from the ring
// latitudes of Gorski et al. (2005): z = 1 - r^2/(3 Ns^2) in the north cap,
// z = 4/3 - 2r/(3 Ns) in the belt, mirrored in the south cap.
double ringTheta(double r, int nside) {
  const double n = nside;
  if (r <= n)
    return std::acos(1.0 - r * r / (3.0 * n * n));
  if (r >= 3.0 * n)
    return kPi - ringTheta(4.0 * n - r, nside);
  return std::acos(4.0 / 3.0 - 2.0 * r / (3.0 * n));
}

int ringCount(int r, int nside) { return 4 * std::min({r, nside, 4 * nside - r}); }

double interpolate(const DirectionSet& set, const std::vector<double>& values, const glm::dvec3& d) {
  double sum = 0.0;
  for (const DirectionSet::Weight& w : set.interpolation(d))
    sum += w.weight * values[w.index];
  return sum;
}

TEST(DirectionSet, CountsAndRingLayout) {
  for (int nside : kNsides) EXPECT_EQ(DirectionSet(nside).nside(), nside);
  forEachNside(kNsides, [&](const DirectionSet& set) {
    const int nside = set.nside();
    const std::size_t n = 12 * static_cast<std::size_t>(nside) * nside;
    ASSERT_EQ(set.size(), n);
    EXPECT_EQ(set.pairCount(), n / 2);
    // Ring by ring from north to south: ring r has 4 min(r, Ns, 4 Ns - r)
    // centres at its latitude, equally spaced in phi from the least phi >= 0.
    std::size_t i = 0;
    for (int r = 1; r < 4 * nside; ++r) {
      const int count = ringCount(r, nside);
      const double step = 2.0 * kPi / count;
      const double z = std::cos(ringTheta(r, nside));
      for (int k = 0; k < count; ++k, ++i) {
        const glm::dvec3& d = set.direction(i);
        ASSERT_NEAR(d.z, z, 1e-14) << "ring " << r << " k " << k;
        double phi = std::atan2(d.y, d.x);
        if (phi < -1e-12)
          phi += 2.0 * kPi;
        const double offset = phi / step - k; // 1/2 or 0: the ring's shift
        ASSERT_TRUE(std::abs(offset - 0.5) < 1e-9 || std::abs(offset) < 1e-9)
            << "ring " << r << " k " << k << " offset " << offset;
      }
    }
    EXPECT_EQ(i, n);
  });
  // The HEALPix software numbering: base pixel 4 (nside 1) is centred on +x.
  EXPECT_LT(glm::length(DirectionSet(1).direction(4) - glm::dvec3(1.0, 0.0, 0.0)), 1e-15);
  EXPECT_LT(glm::length(DirectionSet(1).direction(0) - fromAngles(std::acos(2.0 / 3.0), kPi / 4)),
            1e-15);
}

TEST(DirectionSet, UnitDirectionsOfEqualSolidAngle) {
  forEachNside(kNsides, [&](const DirectionSet& set) {
    long double total = 0.0L; // extended precision: the test is of the angles, not the sum
    for (std::size_t i = 0; i < set.size(); ++i) {
      EXPECT_NEAR(glm::length(set.direction(i)), 1.0, 1e-14);
      EXPECT_DOUBLE_EQ(set.solidAngle(i), 4.0 * kPi / static_cast<double>(set.size()));
      total += set.solidAngle(i);
    }
    EXPECT_NEAR(static_cast<double>(total), 4.0 * kPi, 1e-12);
  });
}

TEST(DirectionSet, RejectsNsideOutOfRange) {
  EXPECT_THROW(DirectionSet(0), std::invalid_argument);
  EXPECT_THROW(DirectionSet(-3), std::invalid_argument);
  EXPECT_THROW(DirectionSet(DirectionSet::kMaxNside + 1), std::invalid_argument);
}

TEST(DirectionSet, AntipodesAreExact) {
  forEachNside(kNsides, [&](const DirectionSet& set) {
    for (std::size_t i = 0; i < set.size(); ++i) {
      const std::size_t j = set.antipode(i);
      ASSERT_LT(j, set.size());
      ASSERT_NE(j, i);
      ASSERT_LT(glm::length(set.direction(j) + set.direction(i)), 1e-12) << i;
      ASSERT_EQ(set.antipode(j), i);
    }
  });
}

TEST(DirectionSet, PairsCoverEveryDirectionOnce) {
  forEachNside(kNsides, [&](const DirectionSet& set) {
    std::vector<int> seen(set.size(), 0);
    for (std::size_t p = 0; p < set.pairCount(); ++p) {
      const std::size_t i = set.pairDirection(p);
      const std::size_t j = set.antipode(i);
      const double z = set.direction(i).z;
      EXPECT_GE(z, 0.0);
      if (z == 0.0) {
        EXPECT_LT(i, j);
      }
      ++seen[i];
      ++seen[j];
      // Each of the two finds its pair; the pair's rays run along i.
      EXPECT_EQ(set.pairOf(i), p);
      EXPECT_EQ(set.pairOf(j), p);
      EXPECT_TRUE(set.isForward(i));
      EXPECT_FALSE(set.isForward(j));
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  });
}

TEST(DirectionSet, WithCountPicksTheNearestCount) {
  EXPECT_EQ(DirectionSet::withCount(0).size(), 12u);
  EXPECT_EQ(DirectionSet::withCount(1).size(), 12u);
  EXPECT_EQ(DirectionSet::withCount(100).size(), 108u); // 108 (nside 3) against 48 and 192
  // Every nside is a HEALPix set, so 1000 gets nside 9: 972, nearer than 768 or 1200.
  EXPECT_EQ(DirectionSet::withCount(1000).size(), 972u);
  EXPECT_EQ(DirectionSet::withCount(10000).size(), 10092u); // nside 29
  for (std::size_t k = 1; k <= 40; ++k) {
    SCOPED_TRACE(k);
    const std::size_t here = 12 * k * k;
    const std::size_t midpoint = (here + 12 * (k + 1) * (k + 1)) / 2; // exact: both are even
    EXPECT_EQ(DirectionSet::withCount(here).nside(), static_cast<int>(k));
    EXPECT_EQ(DirectionSet::withCount(here + 1).nside(), static_cast<int>(k));
    EXPECT_EQ(DirectionSet::withCount(midpoint - 1).nside(), static_cast<int>(k));
    EXPECT_EQ(DirectionSet::withCount(midpoint).nside(), static_cast<int>(k)); // tie: the smaller
    EXPECT_EQ(DirectionSet::withCount(midpoint + 1).nside(), static_cast<int>(k + 1));
  }
}

TEST(DirectionSet, NearestOfACentreIsThatCentre) {
  std::mt19937_64 rng(1);
  forEachNside(kNsides, [&](const DirectionSet& set) {
    for (std::size_t i = 0; i < set.size(); ++i) {
      const glm::dvec3& d = set.direction(i);
      ASSERT_EQ(set.nearest(d), i);
      // Any length.
      ASSERT_EQ(set.nearest(1e-300 * d), i);
      ASSERT_EQ(set.nearest(1e300 * d), i);
      ASSERT_EQ(set.nearest(7.5 * d), i);
      // A cell holds a neighbourhood of its centre (its inradius is of order
      // 1 / nside rad, far beyond 1e-6).
      ASSERT_EQ(set.nearest(nudge(d, 1e-6, rng)), i);
    }
  });
}

// A cell of ring i lies between the latitudes of the continuous rings i - 1
// and i + 1 (its north and south vertices) and within half a pixel width in
// phi of its centre (its east and west vertices; phi is monotone along each
// edge). Over that latitude-longitude box the angle from the centre is
// greatest at a corner, so the largest corner angle over all rings bounds the
// angle from any d to the centre of the cell holding it.
double cellRadiusBound(int nside) {
  double bound = 0.0;
  for (int r = 1; r < 4 * nside; ++r) {
    const glm::dvec3 centre = fromAngles(ringTheta(r, nside), 0.0);
    const double halfWidth = kPi / ringCount(r, nside);
    for (int side : {-1, 1})
      bound = std::max(bound, angleBetween(centre, fromAngles(ringTheta(r + side, nside), halfWidth)));
  }
  return bound;
}

TEST(DirectionSet, NearestLiesWithinTheCellRadius) {
  std::mt19937_64 rng(2);
  forEachNside({1, 4, 29}, [&](const DirectionSet& set) {
    const int nside = set.nside();
    const double bound = cellRadiusBound(nside);
    // The bound is of the pixel size: between half and twice sqrt(4 pi / N).
    EXPECT_GT(bound, 0.5 * std::sqrt(set.solidAngle(0)));
    EXPECT_LT(bound, 2.0 * std::sqrt(set.solidAngle(0)));
    for (int n = 0; n < 100000; ++n) {
      const glm::dvec3 d = randomDirection(rng);
      const std::size_t i = set.nearest(d);
      ASSERT_LT(i, set.size());
      ASSERT_LE(angleBetween(d, set.direction(i)), bound + 1e-12) << n;
    }
  });
}

// Cells of equal area receive equal shares of uniformly random directions: a
// chi-squared test of the counts, at about 5 sigma (fixed seed, deterministic).
TEST(DirectionSet, NearestCellsAreEqualArea) {
  std::mt19937_64 rng(3);
  forEachNside({1, 2, 5}, [&](const DirectionSet& set) {
    const double expected = 400.0;
    std::vector<double> counts(set.size(), 0.0);
    for (std::size_t n = 0; n < 400 * set.size(); ++n)
      counts[set.nearest(randomDirection(rng))] += 1.0;
    double chi2 = 0.0;
    for (double c : counts)
      chi2 += (c - expected) * (c - expected) / expected;
    const double dof = static_cast<double>(set.size() - 1);
    EXPECT_LT(chi2, dof + 5.0 * std::sqrt(2.0 * dof));
  });
}

// Whether d lies in the cell of direction i, by the edge equations of Gorski
// et al. (2005) written as distances from the centre c: in the belt the edges
// cos theta = a +- b phi bound the diamond |Ns dtt| + |(3/4) Ns dz| <= 1/2
// (tt = phi / (pi/2)); in a polar cap the edges cos theta = a + b / phi_t^2 and
// a + b / (pi/2 - phi_t)^2 are the curves of constant tp rho and (1 - tp) rho
// (rho = Ns sqrt(3 (1 - |z|)), tp = tt - q in the centre's quadrant q), and
// bound |d(tp rho)| <= 1/2, |d((1 - tp) rho)| <= 1/2. The cells of rings Ns and
// 3 Ns have a part on each side of |z| = 2/3. `slack` widens (> 0) or
// narrows (< 0) the cell.
bool inCell(const DirectionSet& set, std::size_t i, const glm::dvec3& d, double slack) {
  const double n = set.nside();
  const glm::dvec3& c = set.direction(i);
  auto quadrants = [](const glm::dvec3& v) {
    const double phi = std::atan2(v.y, v.x);
    return (phi < 0.0 ? phi + 2.0 * kPi : phi) / (kPi / 2.0);
  };
  const double tt = quadrants(d), tc = quadrants(c);
  const double z = d.z / glm::length(d);
  if (std::abs(z) <= 2.0 / 3.0) {
    if (std::abs(c.z) > 2.0 / 3.0 + 1e-12)
      return false;
    double dtt = tt - tc;
    dtt -= 4.0 * std::round(dtt / 4.0); // across phi = 0
    return n * std::abs(dtt) + 0.75 * n * std::abs(z - c.z) <= 0.5 + slack;
  }
  if ((z > 0.0) != (c.z > 0.0) || std::abs(c.z) < 2.0 / 3.0 - 1e-12)
    return false;
  auto rho = [&](double zz) { return n * std::sqrt(3.0 * (1.0 - std::abs(zz))); };
  const double q = std::floor(tc);
  double tp = tt - q;
  if (tp > 2.0) // across phi = 0
    tp -= 4.0;
  else if (tp < -2.0)
    tp += 4.0;
  const double tpc = tc - q;
  return std::abs(tp * rho(z) - tpc * rho(c.z)) <= 0.5 + slack &&
         std::abs((1.0 - tp) * rho(z) - (1.0 - tpc) * rho(c.z)) <= 0.5 + slack;
}

// Brute force over all cells: the cell of nearest(d) holds d, and no other
// cell holds it by more than a rounding margin: the cells partition the
// sphere and nearest() finds the right one.
TEST(DirectionSet, NearestAgreesWithTheCellEdges) {
  std::mt19937_64 rng(10);
  forEachNside({1, 2, 3, 4}, [&](const DirectionSet& set) {
    for (int n = 0; n < 10000; ++n) {
      const glm::dvec3 d = randomDirection(rng);
      const std::size_t found = set.nearest(d);
      ASSERT_TRUE(inCell(set, found, d, 1e-9)) << n;
      for (std::size_t i = 0; i < set.size(); ++i)
        if (i != found) {
          ASSERT_FALSE(inCell(set, i, d, -1e-9)) << n << " also in " << i;
        }
    }
  });
}

TEST(DirectionSet, NearestIsAntipodallySymmetric) {
  std::mt19937_64 rng(4);
  forEachNside(kNsides, [&](const DirectionSet& set) {
    for (int n = 0; n < 20000; ++n) {
      const glm::dvec3 d = randomDirection(rng);
      ASSERT_EQ(set.nearest(-d), set.antipode(set.nearest(d))) << n;
    }
  });
}

// The polar-cap and belt formulas meet at |z| = 2/3, inside the cells of
// rings Ns and 3 Ns; cells with a centre on phi = 0 straddle phi = 2 pi.
TEST(DirectionSet, NearestIsConsistentAcrossItsSeams) {
  std::mt19937_64 rng(5);
  forEachNside(kNsides, [&](const DirectionSet& set) {
    const int nside = set.nside();
    for (int n = 0; n < 2000; ++n) {
      const double p = randomPhi(rng);
      for (double z : {2.0 / 3.0, -2.0 / 3.0}) {
        const double s = std::sqrt(1.0 - z * z);
        const glm::dvec3 at(s * std::cos(p), s * std::sin(p), z);
        const std::size_t i = set.nearest(at);
        ASSERT_EQ(set.nearest(at + glm::dvec3(0.0, 0.0, 1e-13)), i);
        ASSERT_EQ(set.nearest(at - glm::dvec3(0.0, 0.0, 1e-13)), i);
      }
    }
    // Vertices of cells on |z| = 2/3, at phi = k pi / (2 Ns), where rounding
    // decides between the cells meeting there: any of them will do.
    for (int k = 0; k < 4 * nside; ++k)
      for (double z0 : {2.0 / 3.0, -2.0 / 3.0}) {
        double z = z0;
        for (int i = 0; i < 3; ++i)
          z = std::nextafter(z, -2.0);
        for (int iz = 0; iz < 7; ++iz, z = std::nextafter(z, 2.0)) {
          double p = k * kPi / (2 * nside);
          for (int i = 0; i < 3; ++i)
            p = std::nextafter(p, -1.0);
          for (int ip = 0; ip < 7; ++ip, p = std::nextafter(p, 7.0)) {
            const double s = std::sqrt(1.0 - z * z);
            const glm::dvec3 d(s * std::cos(p), s * std::sin(p), z);
            const std::size_t found = set.nearest(d);
            ASSERT_LT(found, set.size());
            ASSERT_TRUE(inCell(set, found, d, 1e-9)) << "k " << k << " z " << z << " phi " << p;
          }
        }
      }
    for (std::size_t i = 0; i < set.size(); ++i) {
      const glm::dvec3& d = set.direction(i);
      if (std::abs(d.y) < 1e-12 && d.x > 0.0) {
        ASSERT_EQ(set.nearest(d + glm::dvec3(0.0, 1e-12, 0.0)), i);
        ASSERT_EQ(set.nearest(d - glm::dvec3(0.0, 1e-12, 0.0)), i);
      }
    }
  });
}

TEST(DirectionSet, NearestOfExtremeInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  forEachNside(kNsides, [&](const DirectionSet& set) {
    const std::size_t last = set.size() - 1;
    // Poles: ring 1 (indices 0 .. 3) and ring 4 Ns - 1 (the last 4).
    EXPECT_EQ(set.nearest({0.0, 0.0, 1.0}), 0u);
    EXPECT_EQ(set.nearest({0.0, 0.0, -1.0}), last - 3);
    // Tiny x, y at the poles still give the quadrant of phi.
    EXPECT_EQ(set.nearest({-1e-200, 1e-200, 1.0}), 1u);
    EXPECT_EQ(set.nearest({-1e-200, -1e-200, -1.0}), last - 1);
    EXPECT_EQ(set.nearest({1e-310, -1e-310, 2.0}), 3u); // subnormal components
    // Only the direction matters, at any scale.
    EXPECT_EQ(set.nearest({1e-300, 2e-300, -3e-300}), set.nearest({1.0, 2.0, -3.0}));
    EXPECT_EQ(set.nearest({1e300, -1e300, 1e300}), set.nearest({1.0, -1.0, 1.0}));
    EXPECT_EQ(set.nearest({1e-310, 0.0, 0.0}), set.nearest({1.0, 0.0, 0.0}));
    // Degenerate input is the north pole.
    EXPECT_EQ(set.nearest({0.0, 0.0, 0.0}), 0u);
    EXPECT_EQ(set.nearest({nan, 1.0, 0.0}), 0u);
    EXPECT_EQ(set.nearest({inf, 0.0, 0.0}), 0u);
  });
}

// Brute force: the angle from each centre to its nearest other centre varies
// by less than a factor 2 over the sphere.
TEST(DirectionSet, CentresAreNearlyUniform) {
  forEachNside({2, 8, 16}, [&](const DirectionSet& set) {
    double smallest = kPi, largest = 0.0;
    for (std::size_t i = 0; i < set.size(); ++i) {
      double maxDot = -1.0;
      for (std::size_t j = 0; j < set.size(); ++j)
        if (j != i)
          maxDot = std::max(maxDot, glm::dot(set.direction(i), set.direction(j)));
      const double spacing = std::acos(std::min(maxDot, 1.0));
      smallest = std::min(smallest, spacing);
      largest = std::max(largest, spacing);
    }
    EXPECT_LT(largest / smallest, 2.0);
  });
}

TEST(DirectionSet, InterpolationWeightsArePartitionOfUnity) {
  std::mt19937_64 rng(6);
  forEachNside(kNsides, [&](const DirectionSet& set) {
    std::vector<glm::dvec3> points = {
        {0, 0, 1},  {0, 0, -1}, {0, 0, 0},        {1, 0, 0},  {1, -1e-300, 0.5}, {1e-300, 1e-300, 1},
        {1, 1, -1}, {1, 0, 2.0 / 3.0}, {0.3, -0.2, -2.0 / 3.0}};
    for (int n = 0; n < 50000; ++n)
      points.push_back(randomDirection(rng));
    for (std::size_t i = 0; i < set.size(); ++i) // on the rings
      points.push_back(set.direction(i));
    for (const glm::dvec3& d : points) {
      double sum = 0.0;
      for (const DirectionSet::Weight& w : set.interpolation(d)) {
        ASSERT_LT(w.index, set.size());
        ASSERT_GE(w.weight, 0.0);
        ASSERT_LE(w.weight, 1.0);
        sum += w.weight;
      }
      ASSERT_NEAR(sum, 1.0, 1e-12);
    }
  });
}

TEST(DirectionSet, InterpolationReproducesCentres) {
  std::mt19937_64 rng(7);
  forEachNside(kNsides, [&](const DirectionSet& set) {
    const std::vector<double> values = randomValues(set, rng);
    for (std::size_t i = 0; i < set.size(); ++i) {
      double own = 0.0;
      for (const DirectionSet::Weight& w : set.interpolation(set.direction(i)))
        if (w.index == i)
          own += w.weight;
      ASSERT_GT(own, 1.0 - 1e-9) << i;
      ASSERT_NEAR(interpolate(set, values, set.direction(i)), values[i], 1e-9) << i;
    }
  });
}

// Interpolation of a smooth function: the error falls as the pixels shrink.
// In the belt it is second order (a factor about 16 from nside 8 to 32). Over
// the whole sphere it is first order (a factor about 4): near a pole a ring of
// few centres is a tight circle, and linear interpolation in phi along it
// misses its curvature by an amount of the order of the pixel size.
TEST(DirectionSet, InterpolationConvergesForSmoothFunctions) {
  const glm::dvec3 a(0.7, -0.4, 1.1);
  auto f = [&](const glm::dvec3& d) { return std::exp(glm::dot(a, d)); };
  struct Errors { double all = 0.0, belt = 0.0; };
  auto maxErrors = [&](int nside) {
    const DirectionSet set(nside);
    std::vector<double> values(set.size());
    for (std::size_t i = 0; i < set.size(); ++i)
      values[i] = f(set.direction(i));
    std::mt19937_64 rng(8);
    std::vector<glm::dvec3> points = {{0, 0, 1}, {0, 0, -1}};
    for (int n = 0; n < 20000; ++n)
      points.push_back(randomDirection(rng));
    Errors errors;
    for (const glm::dvec3& d : points) {
      const double error = std::abs(interpolate(set, values, d) - f(d));
      errors.all = std::max(errors.all, error);
      if (std::abs(d.z) < 2.0 / 3.0)
        errors.belt = std::max(errors.belt, error);
    }
    return errors;
  };
  const Errors coarse = maxErrors(8), fine = maxErrors(32);
  EXPECT_LT(coarse.all, 0.1);
  EXPECT_LT(fine.all, coarse.all / 3.0);
  EXPECT_LT(fine.belt, coarse.belt / 8.0);
}

// Continuity for arbitrary data (random values per direction, so that a jump
// in any weight shows): points 1e-9 rad apart interpolate within 1e-6, at
// random points and where the scheme changes: on and next to rings, at and
// near the poles, across phi = 0.
TEST(DirectionSet, InterpolationIsContinuous) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> value(0.0, 1.0);
  forEachNside(kNsides, [&](const DirectionSet& set) {
    const int nside = set.nside();
    const std::vector<double> values = randomValues(set, rng);
    std::vector<glm::dvec3> points;
    for (int n = 0; n < 20000; ++n)
      points.push_back(randomDirection(rng));
    for (int r = 1; r < 4 * nside; ++r)
      for (double offset : {-1e-10, 0.0, 1e-10})
        for (int n = 0; n < 20; ++n)
          points.push_back(fromAngles(ringTheta(r, nside) + offset, randomPhi(rng)));
    for (double theta : {0.0, 1e-12, 1e-9, 1e-6, 1e-3})
      for (int n = 0; n < 20; ++n) {
        points.push_back(fromAngles(theta, randomPhi(rng)));
        points.push_back(fromAngles(kPi - theta, randomPhi(rng)));
      }
    for (int n = 0; n < 200; ++n)
      points.push_back(fromAngles(std::acos(2.0 * value(rng) - 1.0), n % 2 ? 1e-10 : -1e-10));
    for (const glm::dvec3& d : points) {
      const glm::dvec3 e = nudge(d, 1e-9, rng);
      ASSERT_NEAR(interpolate(set, values, d), interpolate(set, values, e), 1e-6)
          << "theta " << std::acos(std::clamp(d.z, -1.0, 1.0)) << " phi " << std::atan2(d.y, d.x);
    }
  });
}

// Over uniformly distributed d, the mean weight of a direction is its share
// of the sphere, 1 / N, wherever the rings are evenly spaced (the hat of
// linear interpolation then integrates to the cell's band of latitude). Where
// the spacing changes it is not, by the scheme's geometry: ring Ns (and 3 Ns)
// sits between a cap gap of (2 Ns - 1) / (3 Ns^2) and a belt gap of 2 / (3 Ns)
// in z, half of each making 1 - 1 / (4 Ns) of a belt ring's band; ring 1 (and
// 4 Ns - 1) takes the whole cap above it besides, which with theta ~ r sqrt(2/3)
// / Ns makes 7/6. The mean is taken by the midpoint rule on an equal-area grid
// in z and phi, fine enough that its error is well below the tolerance.
TEST(DirectionSet, InterpolationMeanWeightsFollowTheRingSpacing) {
  forEachNside({4, 6}, [&](const DirectionSet& set) {
    const int nside = set.nside();
    const int zCells = 1200, phiCells = 600;
    std::vector<double> total(set.size(), 0.0);
    for (int iz = 0; iz < zCells; ++iz)
      for (int ip = 0; ip < phiCells; ++ip) {
        const double z = -1.0 + 2.0 * (iz + 0.5) / zCells;
        const double phi = 2.0 * kPi * (ip + 0.5) / phiCells;
        for (const DirectionSet::Weight& w : set.interpolation(fromAngles(std::acos(z), phi)))
          total[w.index] += w.weight;
      }
    const double samples = static_cast<double>(zCells) * phiCells;
    std::size_t i = 0;
    for (int r = 1; r < 4 * nside; ++r) {
      const int fromPole = std::min(r, 4 * nside - r);
      const double expected = fromPole == 1 ? 7.0 / 6.0 : fromPole == nside ? 1.0 - 0.25 / nside : 1.0;
      for (int k = 0; k < ringCount(r, nside); ++k, ++i) {
        EXPECT_NEAR(total[i] / samples * static_cast<double>(set.size()), expected, 0.01)
            << "ring " << r << " k " << k;
      }
    }
  });
}
} // namespace
} // namespace vlf
