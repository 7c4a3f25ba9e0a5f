#pragma once
// `mpirun -np K vlf build ...`: the ranks of MPI_COMM_WORLD as the core's
// Communicator (src/field/communicator.h). A vlf that mpirun did not start
// never initialises MPI.
#include "field/communicator.h"

#include <exception>
#include <memory>

namespace vlf::cli {

class MpiCommunicator final : public Communicator {
public:
  // MPI initialised when mpirun (or another MPI launcher) started this
  // process; nullptr otherwise.
  static std::unique_ptr<MpiCommunicator> fromLauncher();
  // Whether an MPI launcher started this process.
  static bool launched();
  ~MpiCommunicator() override; // MPI_Finalize
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void sum(std::span<std::uint32_t> values) override;
  void sum(std::span<std::uint64_t> values) override;
  std::uint64_t max(std::uint64_t value) override;
  void share(std::span<double> data, std::span<const std::size_t> partStart) override;
  void exchangeBytes(const void* send, std::size_t valueBytes, std::span<const std::size_t> sendStart,
                     const std::function<void*(std::size_t)>& receive) override;
  void gatherAtRoot(std::span<const std::size_t> itemParts,
                    const std::function<std::vector<std::uint32_t>(std::size_t item)>& make,
                    const std::function<void(std::size_t item, std::vector<std::uint32_t> words)>& take) override;

  // The lowest rank at which `failed` is true, or size() if none: so that
  // the ranks agree on bad input before they depend on each other.
  int firstFailure(bool failed);
  // MPI finalised, then this process ends with `status`.
  [[noreturn]] void finishAndExit(int status);
  // Ends every rank of the job, with status 2, after `error` at this one.
  [[noreturn]] void abortJob(const std::exception& error);

private:
  MpiCommunicator();
  // Every collective counts itself first; the test hook VLF_TEST_RANK_FAILURE
  // (RANK:COLLECTIVE:kill|error) makes rank RANK die or fail there.
  void enterCollective();

  int rank_ = 0, size_ = 1;
  int collectives_ = 0;
  int failRank_ = -1, failAt_ = -1;
  bool failByKill_ = false;
};

} // namespace vlf::cli
