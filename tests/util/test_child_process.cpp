#include "util/child_process.h"

#include "folder_for_tests.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

using namespace vlf;

namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The message of the std::runtime_error that starting `argv` throws.
std::string startError(const std::vector<std::string>& argv, const ChildOptions& options = {}) {
  try {
    waitForChild(startChild(argv, options));
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  ADD_FAILURE() << argv[0] << " started";
  return "";
}

class ChildProcess : public TestWithFolder {};

} // namespace

TEST_F(ChildProcess, TheExitStatusIsPassedThrough) {
  const ChildExit ok = runChild({"/bin/sh", "-c", "exit 0"});
  EXPECT_TRUE(ok.exited);
  EXPECT_EQ(ok.status, 0);
  EXPECT_TRUE(ok.succeeded());
  const ChildExit three = runChild({"/bin/sh", "-c", "exit 3"});
  EXPECT_TRUE(three.exited);
  EXPECT_EQ(three.status, 3);
  EXPECT_FALSE(three.succeeded());
  EXPECT_EQ(three.describe(), "exit status 3");
}

TEST_F(ChildProcess, ASignalThatEndsItIsReported) {
  const ChildExit killed = runChild({"/bin/sh", "-c", "kill -KILL $$"});
  EXPECT_FALSE(killed.exited);
  EXPECT_EQ(killed.signal, SIGKILL);
  EXPECT_FALSE(killed.succeeded());
  EXPECT_EQ(killed.describe(), "killed by signal 9 (Killed)");
}

TEST_F(ChildProcess, ArgumentsArePassedAsTheyAreAndTheProgramFoundInPath) {
  const fs::path out = folder / "out.txt";
  ASSERT_TRUE(runChild({"printf", "[%s]", "two words", "$HOME", "*"}, {.out = out}).succeeded());
  EXPECT_EQ(readText(out), "[two words][$HOME][*]");
}

TEST_F(ChildProcess, StreamsAreRedirectedToFiles) {
  const fs::path in = folder / "in.txt", out = folder / "out.txt", err = folder / "err.txt";
  std::ofstream(in) << "from the file\n";
  std::ofstream(out) << "a longer text written earlier, which the output replaces\n";
  const ChildExit exit =
      runChild({"/bin/sh", "-c", "read line; echo \"out: $line\"; echo \"err: $line\" >&2"}, {.in = in, .out = out, .err = err});
  ASSERT_TRUE(exit.succeeded()) << exit.describe();
  EXPECT_EQ(readText(out), "out: from the file\n");
  EXPECT_EQ(readText(err), "err: from the file\n");
}

TEST_F(ChildProcess, AStreamIsRedirectedToADescriptor) {
  int ends[2];
  ASSERT_EQ(pipe2(ends, O_CLOEXEC), 0);
  const pid_t child = startChild({"/bin/sh", "-c", "echo through the pipe"}, {.out = ends[1]});
  close(ends[1]);
  char buffer[64];
  std::string got;
  for (ssize_t n; (n = read(ends[0], buffer, sizeof buffer)) > 0;) got.append(buffer, std::size_t(n));
  close(ends[0]);
  EXPECT_TRUE(waitForChild(child).succeeded());
  EXPECT_EQ(got, "through the pipe\n");
}

TEST_F(ChildProcess, TheEnvironmentIsReplacedWhenGiven) {
  const fs::path out = folder / "out.txt";
  ASSERT_TRUE(runChild({"/bin/sh", "-c", "echo \"$VLF_GIVEN/${HOME:-unset}\""},
                       {.out = out, .environment = std::vector<std::string>{"VLF_GIVEN=yes"}})
                  .succeeded());
  EXPECT_EQ(readText(out), "yes/unset\n");
}

TEST_F(ChildProcess, RunsInTheWorkingFolderGiven) {
  const fs::path out = folder / "out.txt";
  ASSERT_TRUE(runChild({"/bin/sh", "-c", "pwd"}, {.out = out, .workingFolder = folder}).succeeded());
  EXPECT_EQ(readText(out), fs::canonical(folder).string() + "\n");
  EXPECT_EQ(startError({"/bin/sh", "-c", "exit 0"}, {.workingFolder = folder / "missing"}),
            "cannot run /bin/sh: cannot open its working folder " + (folder / "missing").string() +
                ": No such file or directory");
}

// What this process ignores and this thread blocks is the child's too,
// unless defaultSignals.
TEST_F(ChildProcess, DefaultSignalsUndoWhatThisProcessIgnoresAndBlocks) {
  const std::vector<std::string> terminateItself = {"/bin/sh", "-c", "kill -TERM $$; kill -INT $$; exit 0"};
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGTERM, &ignore, &previous);
  sigset_t interrupt, mask;
  sigemptyset(&interrupt);
  sigaddset(&interrupt, SIGINT);
  pthread_sigmask(SIG_BLOCK, &interrupt, &mask);
  const ChildExit inherited = runChild(terminateItself);
  const ChildExit defaults = runChild(terminateItself, {.defaultSignals = true});
  pthread_sigmask(SIG_SETMASK, &mask, nullptr);
  sigaction(SIGTERM, &previous, nullptr);
  EXPECT_TRUE(inherited.succeeded()) << inherited.describe();
  EXPECT_FALSE(defaults.exited);
  EXPECT_EQ(defaults.signal, SIGTERM) << defaults.describe();
}

TEST_F(ChildProcess, AMissingProgramIsAnErrorNamingIt) {
  const std::string missing = (folder / "no-such-program").string();
  EXPECT_EQ(startError({missing, "--help"}), "cannot run " + missing + ": No such file or directory");
  EXPECT_EQ(startError({"vlf-no-such-program"}), "cannot run vlf-no-such-program: No such file or directory");
}

TEST_F(ChildProcess, AProgramThatCannotBeRunIsAnErrorNamingIt) {
  const fs::path text = folder / "notes.txt";
  std::ofstream(text) << "not a program\n";
  EXPECT_EQ(startError({text.string()}), "cannot run " + text.string() + ": Permission denied");
}

TEST_F(ChildProcess, ARedirectionThatCannotBeOpenedIsAnErrorNamingTheFile) {
  const fs::path out = folder / "missing-folder" / "out.txt";
  EXPECT_EQ(startError({"/bin/sh", "-c", "exit 0"}, {.out = out}),
            "cannot run /bin/sh: cannot open " + out.string() + " for its standard output: No such file or directory");
  EXPECT_EQ(startError({"/bin/sh", "-c", "exit 0"}, {.err = -1}),
            "cannot run /bin/sh: descriptor -1 for its standard error: Bad file descriptor");
}

TEST_F(ChildProcess, WaitingForAProcessThatIsNoChildIsAnError) {
  EXPECT_THROW(waitForChild(getpid()), std::runtime_error);
}
