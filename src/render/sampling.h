#pragma once
// Sample patterns that depend only on their keys, so images do not depend on
// the thread count or on the order in which work is done.

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace vlf {

// PCG output permutation of one 32-bit word (Jarzynski and Olano, "Hash
// Functions for GPU Rendering", JCGT 2020).
std::uint32_t pcgHash(std::uint32_t value);

// Point `index` of a (0,2)-sequence in base 2 (the first two dimensions of
// Sobol's sequence), Owen-scrambled by `seed`: each binary digit of each
// coordinate flipped by a hash of the seed and the digits above it (nested
// scrambling; the deepest digits together, sampling.cpp). The 2^m points
// from any multiple of 2^m form a (0,m,2)-net: each of the 2^m rectangles of
// area 2^-m with sides 2^-k by 2^-(m-k), aligned to their size, holds
// exactly one of them. The scrambling keeps that and makes each point
// uniform on the square, so a mean over them is unbiased; distinct seeds
// give independent patterns.
glm::dvec2 scrambledSobol(std::uint32_t index, std::uint32_t seed);

// Where an image sample's shadow rays lie in its pixel's pattern over the
// emitters: points first, first + 1, ... of the scrambled (0,2)-sequence of
// `seed`. The samples of a pixel take consecutive runs of one sequence, so
// the pixel's shadow rays together are stratified over the emitters, not
// only each sample's own.
struct LightPattern {
  std::uint32_t seed = 0, first = 0;
  glm::dvec2 point(std::uint32_t i) const { return scrambledSobol(first + i, seed); }
};

// What a sample's shadow rays found, so that the renderer can give more rays
// to the pixels that a shadow's edge crosses. Unknown until a shader that
// reports it has traced them.
enum class Visibility : std::uint8_t {
  Unknown,
  Unlit,   // no emitter faces the point, or it reflects nothing: no rays
  Visible, // every ray reached the emitters
  Hidden,  // every ray was stopped
  Partial, // some of each, or no ray where an emitter is seen
};

// The state of one image sample: its stream of uniform numbers, its run of
// the pixel's shadow-ray pattern, and what its shadow rays saw. The numbers
// come from its key alone (a hash of key and counter): no state is shared
// between samples, so images do not depend on the thread count or on the
// order in which the work is done.
class SampleRandom {
public:
  // The pattern defaults to one of the sample's own, from its first point.
  SampleRandom(std::uint32_t a, std::uint32_t b);
  SampleRandom(std::uint32_t a, std::uint32_t b, LightPattern light);
  double uniform(); // in [0, 1)
  const LightPattern& light() const { return light_; }
  Visibility visibility = Visibility::Unknown;

private:
  std::uint32_t key_, counter_ = 0;
  LightPattern light_;
};

// Stratum k of n over the unit square: floor(sqrt n) rows, the n strata shared
// out between them as evenly as possible, so n need not be a square. The
// weight is the stratum's area; the weights of the n strata sum to 1, and
// sum_k weight_k f(lower_k + size_k * xi_k) is an unbiased estimate of the
// integral of f over the square.
struct Stratum {
  glm::dvec2 lower, size;
  double weight;
};
Stratum stratum(int k, int n);

// Element i of a pseudo-random permutation of 0..n-1 chosen by key: an
// invertible hash on the next power of two, walked until it lands below n.
// Padded stratified sampling pairs the strata of different dimensions through
// it, so that each dimension is stratified and the dimensions independent.
std::uint32_t permutedIndex(std::uint32_t i, std::uint32_t n, std::uint32_t key);

} // namespace vlf
