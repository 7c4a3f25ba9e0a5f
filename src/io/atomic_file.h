#pragma once
// Outputs are written to a temporary file beside the target and renamed when
// complete, so a failed or interrupted run leaves no partial file and never
// clobbers an existing one. SIGINT/SIGTERM remove pending temporaries.
#include <cstddef>
#include <filesystem>

namespace vlf {

class AtomicFile {
public:
  // Throws InputError naming the target when its folder does not exist or is
  // not writable.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile(); // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  void commit(); // fsync, then rename over the target

private:
  std::filesystem::path target_, temporary_;
  std::size_t pendingSlot_; // where the interrupt handler finds temporary_
  bool committed_ = false;
};

// Installs the SIGINT/SIGTERM handlers once (idempotent).
void installInterruptCleanup();

// Throws InputError naming `path` unless a file could be created there.
void checkWritable(const std::filesystem::path& path);

} // namespace vlf
