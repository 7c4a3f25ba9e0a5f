#include "io/atomic_file.h"

#include "util/error.h"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace vlf {

namespace {

// Pending temporaries, readable from a signal handler: each slot holds a path
// allocated before publication, so the handler only loads pointers and calls
// unlink(). A slot is released with exchange(nullptr); the string is freed
// only if no handler has started, since one may still be reading it (the
// seq_cst order of `interrupted` and the slots makes this a Dekker handshake).
constexpr std::size_t maxPendingFiles = 256;
std::array<std::atomic<char*>, maxPendingFiles> pendingPaths{};
std::atomic<bool> interrupted{false};
static_assert(std::atomic<char*>::is_always_lock_free);
static_assert(std::atomic<bool>::is_always_lock_free);

std::size_t registerPending(const std::filesystem::path& temporary) {
  const std::string& text = temporary.native();
  char* copy = new char[text.size() + 1];
  std::memcpy(copy, text.c_str(), text.size() + 1);
  for (std::size_t slot = 0; slot < maxPendingFiles; ++slot) {
    char* expected = nullptr;
    if (pendingPaths[slot].compare_exchange_strong(expected, copy)) return slot;
  }
  delete[] copy;
  throw std::runtime_error("more than " + std::to_string(maxPendingFiles) + " output files are being written at once");
}

void unregisterPending(std::size_t slot) {
  char* path = pendingPaths[slot].exchange(nullptr);
  if (!interrupted.load()) delete[] path;
}

extern "C" void removePendingAndReraise(int signal) {
  interrupted.store(true);
  for (auto& slot : pendingPaths) {
    if (const char* path = slot.load()) unlink(path);
  }
  // SA_RESETHAND restored the default action; the re-raised signal is
  // delivered when this handler returns, so the exit status is the usual one.
  raise(signal);
}

std::string temporaryName(const std::filesystem::path& target) {
  static std::atomic<unsigned long> counter{0};
  return "." + target.filename().string() + ".tmp-" + std::to_string(getpid()) + "-" +
         std::to_string(counter.fetch_add(1));
}

[[noreturn]] void cannotWrite(const std::filesystem::path& path, const std::string& reason) {
  throw InputError("cannot write " + path.string() + ": " + reason);
}

} // namespace

void checkWritable(const std::filesystem::path& path) {
  std::error_code error;
  if (path.empty()) throw InputError("cannot write to an empty path");
  if (std::filesystem::is_directory(path, error)) cannotWrite(path, "it is a folder");
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const auto status = std::filesystem::status(folder, error);
  if (!std::filesystem::exists(status)) cannotWrite(path, "the folder " + folder.string() + " does not exist");
  if (!std::filesystem::is_directory(status)) cannotWrite(path, folder.string() + " is not a folder");
  if (access(folder.c_str(), W_OK | X_OK) != 0)
    cannotWrite(path, "the folder " + folder.string() + " is not writable (" + std::strerror(errno) + ")");
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  checkWritable(target_);
  temporary_ = target_.parent_path() / temporaryName(target_);
  pendingSlot_ = registerPending(temporary_);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  // Unlink before unregistering, so that an interrupt in between still finds it.
  unlink(temporary_.c_str());
  unregisterPending(pendingSlot_);
}

void AtomicFile::commit() {
  if (committed_) return;
  // Without fsync a crash soon after the rename could leave an empty target.
  const int fd = open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) cannotWrite(target_, std::string("the temporary file is missing (") + std::strerror(errno) + ")");
  const bool synced = fsync(fd) == 0;
  const int syncError = errno;
  close(fd);
  if (!synced) cannotWrite(target_, std::string("fsync failed (") + std::strerror(syncError) + ")");
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
    cannotWrite(target_, std::string("rename failed (") + std::strerror(errno) + ")");
  committed_ = true;
  unregisterPending(pendingSlot_);
}

void installInterruptCleanup() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    struct sigaction action {};
    action.sa_handler = removePendingAndReraise;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    for (int signal : {SIGINT, SIGTERM}) {
      struct sigaction previous {};
      sigaction(signal, nullptr, &previous);
      // A shell that started us with the signal ignored (nohup, `&`) meant it.
      if (previous.sa_handler != SIG_IGN) sigaction(signal, &action, nullptr);
    }
  });
}

} // namespace vlf
