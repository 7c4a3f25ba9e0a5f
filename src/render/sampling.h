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

// Uniform numbers for one sample, from its key alone (a hash of key and
// counter): no state is shared between samples, so images do not depend on the
// thread count or on the order in which the work is done.
class SampleRandom {
public:
  SampleRandom(std::uint32_t a, std::uint32_t b);
  double uniform(); // in [0, 1)

private:
  std::uint32_t key_, counter_ = 0;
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
