#include "field/communicator.h"

#include <cstring>
#include <utility>

namespace vlf {

namespace {
class OneProcess final : public Communicator {
public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void sum(std::span<std::uint32_t>) override {}
  void sum(std::span<std::uint64_t>) override {}
  std::uint64_t max(std::uint64_t value) override { return value; }
  void share(std::span<double>, std::span<const std::size_t>) override {}
  void exchangeBytes(const void* send, std::size_t valueBytes, std::span<const std::size_t> sendStart,
                     const std::function<void*(std::size_t)>& receive) override {
    if (const std::size_t count = sendStart.back(); count > 0) std::memcpy(receive(count), send, count * valueBytes);
  }
  void gatherAtRoot(std::span<const std::size_t> itemParts,
                    const std::function<std::vector<std::uint32_t>(std::size_t item)>& make,
                    const std::function<void(std::size_t item, std::vector<std::uint32_t> words)>& take) override {
    for (std::size_t item = 0; item < itemParts.back(); ++item) take(item, make(item));
  }
};
} // namespace

Communicator& oneProcess() {
  static OneProcess one;
  return one;
}

std::vector<std::size_t> parts(std::size_t count, int ranks, std::size_t scale) {
  std::vector<std::size_t> start(std::size_t(ranks) + 1);
  for (int r = 0; r <= ranks; ++r) start[std::size_t(r)] = scale * partBegin(count, r, ranks);
  return start;
}

} // namespace vlf
