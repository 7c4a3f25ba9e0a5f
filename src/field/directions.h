#pragma once
// Equal-area direction set over the sphere: the HEALPix pixel centres in the
// ring scheme (Gorski et al. 2005, ApJ 622, 759), in antipodal pairs.
// N = 12 nside^2 directions, each of solid angle 4 pi / N. Indices run ring by
// ring from the north pole (z = +1) to the south pole, and within a ring
// eastwards from phi = 0 (phi is measured from +x towards +y).
#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

namespace vlf {

class DirectionSet {
public:
  // Up to this nside every index computation below is exact in double and
  // int64 arithmetic (12 nside^2 < 2^44); far more directions than fit memory.
  static constexpr int kMaxNside = 1 << 20;

  // std::invalid_argument unless 1 <= nside <= kMaxNside.
  explicit DirectionSet(int nside);
  // The set whose count 12 nside^2 is nearest to `count`, over every
  // nside >= 1 (not only powers of two); a tie goes to the smaller set.
  static DirectionSet withCount(std::size_t count);

  int nside() const { return nside_; }
  std::size_t size() const { return directions_.size(); }
  // Unit vector (sin theta cos phi, sin theta sin phi, cos theta).
  const glm::dvec3& direction(std::size_t i) const { return directions_[i]; }
  // The same for every direction: the set is equal-area.
  double solidAngle(std::size_t) const { return 4.0 * std::numbers::pi / static_cast<double>(size()); }
  // The index of -direction(i), by index arithmetic (constant time).
  std::size_t antipode(std::size_t i) const;

  // Pairs: pair p owns direction pairDirection(p) (z > 0, or z == 0 and the
  // smaller index of the two) and its antipode; size() / 2 pairs. As indices
  // run from north to south, these are exactly the first size() / 2 indices.
  std::size_t pairCount() const { return size() / 2; }
  std::size_t pairDirection(std::size_t pair) const { return pair; }
  // The pair carrying direction i (its subfield), and whether i is the
  // pair's own direction, the one its rays run along, rather than its antipode.
  std::size_t pairOf(std::size_t i) const { return pairOf_[i]; }
  bool isForward(std::size_t i) const { return i < pairCount(); }

  // Constant time: the direction whose HEALPix cell contains d (d need not be
  // unit). Usually, not always, the nearest centre: cells are not Voronoi
  // cells. A zero or non-finite d is taken as the north pole (0, 0, 1).
  std::size_t nearest(const glm::dvec3& d) const;
  // Constant time: four directions and weights in [0, 1] summing to 1 that
  // interpolate a function on the sphere continuously at d (HEALPix ring
  // bilinear scheme: linear in theta between the two rings bracketing d,
  // linear in phi between the two centres bracketing d on each ring; above
  // the first ring or below the last the pole takes the mean of that ring).
  // Weight 1 on direction i at direction(i). The error for a smooth function
  // is second order in the pixel size in the belt, first order near the poles
  // (linear in phi along rings of few centres). Degenerate d as for nearest().
  struct Weight { std::size_t index; double weight; };
  std::array<Weight, 4> interpolation(const glm::dvec3& d) const;

private:
  // Ring r = 1 .. 4 nside - 1 of centres at colatitude theta, holding `count`
  // centres at phi = (k + shift) 2 pi / count, k = 0 .. count - 1, which are
  // directions start .. start + count - 1. Entries 0 and 4 nside stand for the
  // poles (count 0, theta 0 and pi).
  struct Ring {
    std::size_t start;
    std::int64_t count;
    double shift;
    double theta;
  };
  // The two centres of ring r bracketing phi and the linear weight of the second.
  struct Bracket {
    std::size_t first, second;
    double weightSecond;
  };

  Bracket bracket(const Ring& ring, double phi) const;
  // Ring number and position k within the ring of direction i.
  std::array<std::int64_t, 2> ringOf(std::size_t i) const;

  int nside_;
  std::vector<Ring> rings_;
  std::vector<glm::dvec3> directions_;
  std::vector<std::uint32_t> pairOf_;
};

} // namespace vlf
