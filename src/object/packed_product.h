#pragma once
// The placement's matrix products (object/field_update.h) in single
// precision, a side's three channels in one SSE register: each product streams
// a few million couplings, and one multiply-add of four floats per coupling,
// from half the bytes, is most of the gain. The solve itself (the iterate, the
// conjugate-gradient sums, the ledger) stays in double: a product's relative
// error, about 1e-7, is far below the solve's tolerance and the ledger's 1e-6.
#include <glm/glm.hpp>
#include <xmmintrin.h>

#include <array>
#include <cstddef>
#include <vector>

namespace vlf {

struct alignas(16) Packed {
  __m128 v;
};

inline Packed pack(const glm::dvec3& c) { return {_mm_setr_ps(float(c.x), float(c.y), float(c.z), 0.0f)}; }

// y_row += g x, the step every product is made of.
inline void multiplyAdd(Packed& y, float g, const Packed& x) { y.v = _mm_add_ps(y.v, _mm_mul_ps(_mm_set1_ps(g), x.v)); }

// Work space reused from product to product: the packed operand, and one
// buffer per fixed chunk of the work, added in chunk order, so that the sums
// are the same for any thread count.
struct ProductBuffers {
  static constexpr std::size_t chunks = 4;
  std::vector<Packed> operand;
  std::array<std::vector<Packed>, chunks> chunk;

  void packOperand(const std::vector<glm::dvec3>& x);
  // The sum of the chunks' buffers at `row`, in chunk order.
  glm::dvec3 chunkSum(std::size_t row) const;
};

} // namespace vlf
