#include "util/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <utility>

extern char** environ;

namespace vlf {

namespace {

// posix_spawn's file actions and attributes for one start, and the files
// opened for its redirections, released however the start goes.
class SpawnSettings {
public:
  explicit SpawnSettings(std::string program) : program_(std::move(program)) {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
  }
  ~SpawnSettings() {
    for (int fd : opened_) close(fd);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
  }
  SpawnSettings(const SpawnSettings&) = delete;
  SpawnSettings& operator=(const SpawnSettings&) = delete;

  // The child's descriptor `target` (0, 1 or 2) as `stream` says. Files are
  // opened here rather than by the child, so that a failure names the file
  // instead of passing for the program's.
  void redirect(int target, const ChildStream& stream) {
    int from = -1;
    if (const auto* path = std::get_if<std::filesystem::path>(&stream)) {
      const int flags = target == STDIN_FILENO ? O_RDONLY : O_WRONLY | O_CREAT | O_TRUNC;
      from = open(path->c_str(), flags | O_CLOEXEC, 0644);
      if (from < 0) fail("cannot open " + path->string() + " for its " + streamName(target), errno);
      opened_.push_back(from);
    } else if (const int* fd = std::get_if<int>(&stream)) {
      from = *fd;
    } else {
      return;
    }
    if (const int error = posix_spawn_file_actions_adddup2(&actions, from, target))
      fail("descriptor " + std::to_string(from) + " for its " + streamName(target), error);
  }

  // The child's working folder: opened here too, for the same reason.
  void changeFolder(const std::filesystem::path& folder) {
    const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) fail("cannot open its working folder " + folder.string(), errno);
    opened_.push_back(fd);
    if (const int error = posix_spawn_file_actions_addfchdir_np(&actions, fd))
      fail("working folder " + folder.string(), error);
  }

  void setDefaultSignals() {
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attributes, &all);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  }

  [[noreturn]] void fail(const std::string& problem, int error) const {
    throw std::runtime_error("cannot run " + program_ + ": " + (problem.empty() ? "" : problem + ": ") +
                             std::strerror(error));
  }

  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;

private:
  static const char* streamName(int target) {
    return target == STDIN_FILENO ? "standard input" : target == STDOUT_FILENO ? "standard output" : "standard error";
  }

  std::string program_;
  std::vector<int> opened_;
};

// A null-terminated array of pointers into `strings`, as exec takes.
std::vector<char*> pointersTo(const std::vector<std::string>& strings) {
  std::vector<char*> pointers;
  for (const std::string& s : strings) pointers.push_back(const_cast<char*>(s.c_str()));
  pointers.push_back(nullptr);
  return pointers;
}

} // namespace

pid_t startChild(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty()) throw std::invalid_argument("startChild: no program");
  SpawnSettings settings(argv[0]);
  settings.redirect(STDIN_FILENO, options.in);
  settings.redirect(STDOUT_FILENO, options.out);
  settings.redirect(STDERR_FILENO, options.err);
  if (options.defaultSignals) settings.setDefaultSignals();
  if (!options.workingFolder.empty()) settings.changeFolder(options.workingFolder);
  const std::vector<char*> arguments = pointersTo(argv);
  const std::vector<char*> environment = options.environment ? pointersTo(*options.environment) : std::vector<char*>{};
  pid_t pid = -1;
  if (const int error = posix_spawnp(&pid, arguments[0], &settings.actions, &settings.attributes, arguments.data(),
                                     options.environment ? environment.data() : environ))
    settings.fail("", error);
  return pid;
}

ChildExit ChildExit::fromWaitStatus(int waitStatus) {
  ChildExit exit;
  exit.exited = WIFEXITED(waitStatus);
  if (exit.exited) exit.status = WEXITSTATUS(waitStatus);
  if (WIFSIGNALED(waitStatus)) exit.signal = WTERMSIG(waitStatus);
  return exit;
}

std::string ChildExit::describe() const {
  if (exited) return "exit status " + std::to_string(status);
  return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
}

ChildExit waitForChild(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waiting for process " + std::to_string(pid) + ": " + std::strerror(errno));
  return ChildExit::fromWaitStatus(status);
}

ChildExit runChild(const std::vector<std::string>& argv, const ChildOptions& options) {
  return waitForChild(startChild(argv, options));
}

} // namespace vlf
