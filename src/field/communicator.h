#pragma once
// The processes a field is built across (docs/ARCHITECTURE.md, "Distributed
// build"): this one alone, or the ranks of an MPI job
// (pipelines/mpi_communicator.h). The core sees only these collectives, so it
// needs no MPI. Every rank makes each call, in the same order.
//
// What is split is split in contiguous parts in rank order, so a result
// assembled from the parts is the one-process result bit for bit: integers
// are summed (exact in any order), doubles only copied.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <type_traits>
#include <vector>

namespace vlf {

class Communicator {
public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Element-wise sums over the ranks, in place.
  virtual void sum(std::span<std::uint32_t> values) = 0;
  virtual void sum(std::span<std::uint64_t> values) = 0;
  virtual std::uint64_t max(std::uint64_t value) = 0;
  // Rank r holds data[partStart[r] .. partStart[r + 1]) (size() + 1 entries);
  // afterwards every rank holds every part.
  virtual void share(std::span<double> data, std::span<const std::size_t> partStart) = 0;
  // The values of `send` from sendStart[r] to sendStart[r + 1] go to rank r;
  // returns what each rank sent to this one, in rank order.
  template <typename Value> std::vector<Value> exchange(const std::vector<Value>& send,
                                                        std::span<const std::size_t> sendStart) {
    static_assert(std::is_trivially_copyable_v<Value>);
    std::vector<Value> received;
    exchangeBytes(send.data(), sizeof(Value), sendStart, [&](std::size_t count) {
      received.resize(count);
      return static_cast<void*>(received.data());
    });
    return received;
  }
  // exchange() for values of `valueBytes` bytes: `receive(count)` gives
  // where the `count` values that arrive go.
  virtual void exchangeBytes(const void* send, std::size_t valueBytes, std::span<const std::size_t> sendStart,
                             const std::function<void*(std::size_t)>& receive) = 0;
  // Items 0 .. itemParts.back() to rank 0 one at a time, so that no rank
  // holds more than one in transit: each rank makes those of its part
  // (itemParts[r] .. itemParts[r + 1]) with `make`, and rank 0 takes every
  // item, in order, with `take`.
  virtual void gatherAtRoot(std::span<const std::size_t> itemParts,
                            const std::function<std::vector<std::uint32_t>(std::size_t item)>& make,
                            const std::function<void(std::size_t item, std::vector<std::uint32_t> words)>& take) = 0;
};

// This process alone: every collective is the identity.
Communicator& oneProcess();

// The first of the `count` items that rank `rank` of `ranks` takes (its part
// runs to the next rank's first).
inline std::size_t partBegin(std::size_t count, int rank, int ranks) {
  return count * std::size_t(rank) / std::size_t(ranks);
}
// partBegin for every rank, and `count` after them: the parts of `count` items.
std::vector<std::size_t> parts(std::size_t count, int ranks, std::size_t scale = 1);

} // namespace vlf
