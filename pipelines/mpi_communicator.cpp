#include "mpi_communicator.h"

#include <mpi.h>

#include <climits>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

namespace vlf::cli {

namespace {
// MPI counts are ints: a larger part has to be split across more ranks.
int messageCount(std::size_t count) {
  if (count > std::size_t(INT_MAX))
    throw std::length_error("a part of " + std::to_string(count) +
                            " values is too large for one MPI message; split the build across more ranks");
  return int(count);
}

// Sums `count` values at `data` in place, in slices an int can count.
void sumInPlace(void* data, std::size_t count, std::size_t bytesPerValue, MPI_Datatype type) {
  constexpr std::size_t slice = std::size_t(1) << 30;
  for (std::size_t at = 0; at < count; at += slice)
    MPI_Allreduce(MPI_IN_PLACE, static_cast<char*>(data) + at * bytesPerValue, int(std::min(slice, count - at)), type,
                  MPI_SUM, MPI_COMM_WORLD);
}
} // namespace

bool MpiCommunicator::launched() {
  // Open MPI's and MPICH's launchers say so in the environment.
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE");
}

std::unique_ptr<MpiCommunicator> MpiCommunicator::fromLauncher() {
  if (!launched()) return nullptr;
  return std::unique_ptr<MpiCommunicator>(new MpiCommunicator());
}

MpiCommunicator::MpiCommunicator() {
  MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  if (const char* hook = std::getenv("VLF_TEST_RANK_FAILURE")) {
    char how[16] = {};
    if (std::sscanf(hook, "%d:%d:%15s", &failRank_, &failAt_, how) != 3)
      throw std::invalid_argument(std::string("VLF_TEST_RANK_FAILURE '") + hook + "' is not RANK:COLLECTIVE:kill|error");
    failByKill_ = std::string(how) == "kill";
  }
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::enterCollective() {
  if (rank_ == failRank_ && collectives_ == failAt_) {
    if (failByKill_) std::raise(SIGKILL);
    throw std::runtime_error("failure injected at collective " + std::to_string(failAt_));
  }
  ++collectives_;
}

void MpiCommunicator::sum(std::span<std::uint32_t> values) {
  enterCollective();
  sumInPlace(values.data(), values.size(), sizeof(std::uint32_t), MPI_UINT32_T);
}

void MpiCommunicator::sum(std::span<std::uint64_t> values) {
  enterCollective();
  sumInPlace(values.data(), values.size(), sizeof(std::uint64_t), MPI_UINT64_T);
}

std::uint64_t MpiCommunicator::max(std::uint64_t value) {
  enterCollective();
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  return value;
}

void MpiCommunicator::share(std::span<double> data, std::span<const std::size_t> partStart) {
  enterCollective();
  const std::size_t ranks = static_cast<std::size_t>(size_);
  std::vector<int> counts(ranks), offsets(ranks);
  for (std::size_t r = 0; r < counts.size(); ++r) {
    counts[r] = messageCount(partStart[r + 1] - partStart[r]);
    offsets[r] = messageCount(partStart[r]);
  }
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, data.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                 MPI_COMM_WORLD);
}

void MpiCommunicator::exchangeBytes(const void* send, std::size_t valueBytes, std::span<const std::size_t> sendStart,
                                    const std::function<void*(std::size_t)>& receive) {
  enterCollective();
  const std::size_t ranks = std::size_t(size_);
  std::vector<int> sendCounts(ranks), sendOffsets(ranks), receiveCounts(ranks), receiveOffsets(ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    sendCounts[r] = messageCount(sendStart[r + 1] - sendStart[r]);
    sendOffsets[r] = messageCount(sendStart[r]);
  }
  MPI_Alltoall(sendCounts.data(), 1, MPI_INT, receiveCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (std::size_t r = 0; r < ranks; ++r) {
    receiveOffsets[r] = messageCount(total);
    total += std::size_t(receiveCounts[r]);
  }
  MPI_Datatype value;
  MPI_Type_contiguous(int(valueBytes), MPI_BYTE, &value);
  MPI_Type_commit(&value);
  MPI_Alltoallv(send, sendCounts.data(), sendOffsets.data(), value, receive(total), receiveCounts.data(),
                receiveOffsets.data(), value, MPI_COMM_WORLD);
  MPI_Type_free(&value);
}

void MpiCommunicator::gatherAtRoot(std::span<const std::size_t> itemParts,
                                   const std::function<std::vector<std::uint32_t>(std::size_t item)>& make,
                                   const std::function<void(std::size_t item, std::vector<std::uint32_t> words)>& take) {
  enterCollective();
  // Messages from one rank arrive in the order sent, so rank 0 takes the
  // items in order by receiving from each part's rank in turn.
  constexpr int tag = 14;
  const std::size_t rank = std::size_t(rank_);
  if (rank != 0) {
    for (std::size_t item = itemParts[rank]; item < itemParts[rank + 1]; ++item) {
      const std::vector<std::uint32_t> words = make(item);
      MPI_Send(words.data(), messageCount(words.size()), MPI_UINT32_T, 0, tag, MPI_COMM_WORLD);
    }
    return;
  }
  for (std::size_t from = 0; from + 1 < itemParts.size(); ++from)
    for (std::size_t item = itemParts[from]; item < itemParts[from + 1]; ++item) {
      if (from == 0) {
        take(item, make(item));
        continue;
      }
      MPI_Status status;
      MPI_Probe(int(from), tag, MPI_COMM_WORLD, &status);
      int count = 0;
      MPI_Get_count(&status, MPI_UINT32_T, &count);
      std::vector<std::uint32_t> words(static_cast<std::size_t>(count));
      MPI_Recv(words.data(), count, MPI_UINT32_T, int(from), tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      take(item, std::move(words));
    }
}

int MpiCommunicator::firstFailure(bool failed) {
  enterCollective();
  int first = failed ? rank_ : size_;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return first;
}

void MpiCommunicator::finishAndExit(int status) {
  MPI_Finalize();
  std::exit(status);
}

void MpiCommunicator::abortJob(const std::exception& error) {
  std::cerr << "vlf: error: rank " << rank_ << " of " << size_ << ": " << error.what() << std::endl;
  MPI_Abort(MPI_COMM_WORLD, 2);
  std::_Exit(2);
}

} // namespace vlf::cli
