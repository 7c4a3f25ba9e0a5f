#include "object/packed_product.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace vlf {

void ProductBuffers::packOperand(const std::vector<glm::dvec3>& x) {
  operand.resize(x.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, x.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) operand[i] = pack(x[i]);
  });
}

glm::dvec3 ProductBuffers::chunkSum(std::size_t row) const {
  __m128 sum = chunk[0][row].v;
  for (std::size_t c = 1; c < chunks; ++c) sum = _mm_add_ps(sum, chunk[c][row].v);
  alignas(16) float f[4];
  _mm_store_ps(f, sum);
  return {f[0], f[1], f[2]};
}

} // namespace vlf
