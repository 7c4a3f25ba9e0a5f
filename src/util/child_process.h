#pragma once
// Programs run as child processes: without a shell, so that an argument
// reaches the program as it is whatever it holds, and through posix_spawn
// rather than fork, which a process with threads (TBB's, VTK's) cannot use
// safely.
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace vlf {

// Where one of the child's standard streams goes: where this process's goes
// (the default), a file (opened to read for standard input; created or
// truncated for the others), or a file descriptor of this process.
using ChildStream = std::variant<std::monostate, std::filesystem::path, int>;

// Every member has a default, so that a designated initializer names only
// what it changes (and GCC's -Wmissing-field-initializers stays quiet).
struct ChildOptions {
  ChildStream in{}, out{}, err{};
  // The child's whole environment, NAME=VALUE entries; this process's when unset.
  std::optional<std::vector<std::string>> environment{};
  // The child's working folder; this process's when empty. (The files of
  // in, out and err are opened before the child moves there.)
  std::filesystem::path workingFolder{};
  // Every signal at its default action and none blocked in the child, rather
  // than what this process ignores and the calling thread blocks: for a child
  // that must end on SIGINT or SIGTERM, or that must not inherit a mask set
  // for this process's own threads.
  bool defaultSignals = false;
};

// Starts argv[0] (looked up in PATH when it has no slash) with the arguments
// argv; its process id, for waitForChild. std::runtime_error "cannot run
// PROGRAM: REASON" when it does not start (no such program, not executable,
// a redirection's file that cannot be opened, no such working folder).
pid_t startChild(const std::vector<std::string>& argv, const ChildOptions& options = {});

// How a child ended.
struct ChildExit {
  bool exited = false; // else killed by `signal`
  int status = -1;     // the exit status, when it exited
  int signal = 0;

  static ChildExit fromWaitStatus(int waitStatus);
  bool succeeded() const { return exited && status == 0; }
  // "exit status 3" or "killed by signal 9 (Killed)".
  std::string describe() const;
};

// Waits for child `pid` to end; std::runtime_error when it is not a child of
// this process.
ChildExit waitForChild(pid_t pid);

// startChild, then waitForChild.
ChildExit runChild(const std::vector<std::string>& argv, const ChildOptions& options = {});

} // namespace vlf
