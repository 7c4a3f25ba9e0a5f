#include "render/sampling.h"

#include <algorithm>
#include <cmath>

namespace vlf {

std::uint32_t pcgHash(std::uint32_t value) {
  const std::uint32_t state = value * 747796405u + 2891336453u;
  const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

SampleRandom::SampleRandom(std::uint32_t a, std::uint32_t b) : key_(pcgHash(a ^ pcgHash(b))), light_{pcgHash(key_), 0} {}

SampleRandom::SampleRandom(std::uint32_t a, std::uint32_t b, LightPattern light)
    : key_(pcgHash(a ^ pcgHash(b))), light_(light) {}

double SampleRandom::uniform() {
  // Consecutive counters are spread by the golden-ratio increment before hashing.
  return pcgHash(key_ + 0x9e3779b9u * counter_++) * 0x1p-32;
}

namespace {

// The digits of a coordinate, most significant first, down to this depth
// are flipped one by one, each by a hash of the digits above it (Owen's
// nested scrambling); the digits below it together, by one hash of the
// first ones. Every flip depends only on the digits above, so intervals map
// onto intervals at every depth: nets stay nets and each point stays
// uniform. Scrambling every digit apart would only make the deeper flips
// independent, at twice the cost, for patterns of more than 2^depth points
// per pixel (64 at the default light samples).
constexpr int scrambledDigits = 6;

std::uint32_t owenScramble(std::uint32_t x, std::uint32_t seed) {
  std::uint32_t flips = 0;
  for (int digit = 0; digit < scrambledDigits; ++digit) {
    // The node of the binary tree of intervals that holds x at this depth:
    // its digits above, behind a leading one that marks the depth.
    const std::uint32_t node = (digit == 0 ? 0u : x >> (32 - digit)) | (1u << digit);
    flips |= (pcgHash(node ^ seed) >> 31) << (31 - digit);
  }
  const std::uint32_t leaf = (x >> (32 - scrambledDigits)) | (1u << scrambledDigits);
  flips |= pcgHash(leaf ^ pcgHash(seed)) >> scrambledDigits;
  return x ^ flips;
}

std::uint32_t reverseBits(std::uint32_t k) {
  k = (k << 16) | (k >> 16);
  k = ((k & 0x00FF00FFu) << 8) | ((k & 0xFF00FF00u) >> 8);
  k = ((k & 0x0F0F0F0Fu) << 4) | ((k & 0xF0F0F0F0u) >> 4);
  k = ((k & 0x33333333u) << 2) | ((k & 0xCCCCCCCCu) >> 2);
  return ((k & 0x55555555u) << 1) | ((k & 0xAAAAAAAAu) >> 1);
}

// Sobol's second dimension: the generator matrix is Pascal's triangle mod 2,
// column j the one before it xor itself shifted by one.
std::uint32_t sobolSecond(std::uint32_t index) {
  std::uint32_t result = 0;
  for (std::uint32_t column = 1u << 31; index != 0; index >>= 1, column ^= column >> 1)
    if (index & 1u) result ^= column;
  return result;
}

} // namespace

glm::dvec2 scrambledSobol(std::uint32_t index, std::uint32_t seed) {
  // Each coordinate scrambled by its own seed.
  const std::uint32_t x = owenScramble(reverseBits(index), pcgHash(seed ^ 0x5bd1e995u)),
                      y = owenScramble(sobolSecond(index), pcgHash(seed ^ 0x1b873593u));
  return {x * 0x1p-32, y * 0x1p-32};
}

Stratum stratum(int k, int n) {
  const int rows = std::max(1, int(std::sqrt(double(n))));
  // The first n % rows rows hold one stratum more than the others.
  const int narrow = n / rows, wide = narrow + 1, wideRows = n % rows;
  int row, column, columns;
  if (k < wideRows * wide) {
    row = k / wide;
    column = k % wide;
    columns = wide;
  } else {
    row = wideRows + (k - wideRows * wide) / narrow;
    column = (k - wideRows * wide) % narrow;
    columns = narrow;
  }
  const glm::dvec2 size(1.0 / columns, 1.0 / rows);
  return {glm::dvec2(column, row) * size, size, size.x * size.y};
}

std::uint32_t permutedIndex(std::uint32_t i, std::uint32_t n, std::uint32_t key) {
  if (n <= 1) return 0;
  std::uint32_t mask = n - 1;
  mask |= mask >> 1, mask |= mask >> 2, mask |= mask >> 4, mask |= mask >> 8, mask |= mask >> 16;
  const std::uint32_t seed = pcgHash(key);
  // Each step is a bijection of [0, mask]: xor with a key, multiplication by
  // an odd number and xor-shifts right, all modulo mask + 1. Cycle walking
  // keeps the result a bijection of [0, n).
  do {
    i ^= seed;
    i = (i * 0x9e3779b1u) & mask;
    i ^= (i & mask) >> 4;
    i = (i * (seed | 1u)) & mask;
    i ^= (i & mask) >> 7;
    i = (i * 0x85ebca6bu) & mask;
    i ^= (i & mask) >> 11;
  } while (i >= n);
  return i;
}

} // namespace vlf
