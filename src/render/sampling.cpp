#include "render/sampling.h"

#include <algorithm>
#include <cmath>

namespace vlf {

std::uint32_t pcgHash(std::uint32_t value) {
  const std::uint32_t state = value * 747796405u + 2891336453u;
  const std::uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

SampleRandom::SampleRandom(std::uint32_t a, std::uint32_t b) : key_(pcgHash(a ^ pcgHash(b))) {}

double SampleRandom::uniform() {
  // Consecutive counters are spread by the golden-ratio increment before hashing.
  return pcgHash(key_ + 0x9e3779b9u * counter_++) * 0x1p-32;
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
