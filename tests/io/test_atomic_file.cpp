#include "io/atomic_file.h"

#include "folder_for_tests.h"
#include "util/error.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

class AtomicFileTest : public TestWithFolder {
protected:
  std::size_t entries() const { return std::size_t(std::distance(fs::directory_iterator(folder), {})); }
};

void writeText(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(AtomicFileTest, CommittedFileHasTheContent) {
  const fs::path target = folder / "out.txt";
  {
    vlf::AtomicFile file(target);
    EXPECT_EQ(file.temporary().parent_path(), folder);
    writeText(file.temporary(), "complete");
    EXPECT_FALSE(fs::exists(target));
    file.commit();
  }
  EXPECT_EQ(readText(target), "complete");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, ExceptionBeforeCommitLeavesNothing) {
  const fs::path target = folder / "out.txt";
  EXPECT_THROW(
      {
        vlf::AtomicFile file(target);
        writeText(file.temporary(), "partial");
        throw std::runtime_error("render failed");
      },
      std::runtime_error);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFileTest, FailedWriteKeepsThePreviousTarget) {
  const fs::path target = folder / "out.txt";
  writeText(target, "previous");
  try {
    vlf::AtomicFile file(target);
    writeText(file.temporary(), "partial");
    throw std::runtime_error("render failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(readText(target), "previous");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, CommitReplacesThePreviousTarget) {
  const fs::path target = folder / "out.txt";
  writeText(target, "previous");
  vlf::AtomicFile file(target);
  writeText(file.temporary(), "new");
  file.commit();
  EXPECT_EQ(readText(target), "new");
}

TEST_F(AtomicFileTest, MissingFolderNamesThePath) {
  const fs::path target = folder / "missing" / "out.txt";
  try {
    vlf::AtomicFile file(target);
    FAIL() << "no InputError";
  } catch (const vlf::InputError& error) {
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos) << error.what();
  }
}

TEST_F(AtomicFileTest, CheckWritableRejectsFoldersAndFilesAsFolders) {
  EXPECT_NO_THROW(vlf::checkWritable(folder / "new.txt"));
  EXPECT_THROW(vlf::checkWritable(folder), vlf::InputError);
  writeText(folder / "file", "x");
  EXPECT_THROW(vlf::checkWritable(folder / "file" / "out.txt"), vlf::InputError);
  EXPECT_THROW(vlf::checkWritable(folder / "missing" / "out.txt"), vlf::InputError);
}

TEST_F(AtomicFileTest, CheckWritableRejectsReadOnlyFolder) {
  if (geteuid() == 0) GTEST_SKIP() << "root can write into read-only folders";
  const fs::path readOnly = folder / "read-only";
  fs::create_directory(readOnly);
  fs::permissions(readOnly, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    vlf::checkWritable(readOnly / "out.txt");
    ADD_FAILURE() << "no InputError";
  } catch (const vlf::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("not writable"), std::string::npos) << error.what();
  }
  fs::permissions(readOnly, fs::perms::owner_all);
}

TEST_F(AtomicFileTest, SigtermDuringWriteRemovesTheTemporary) {
  const fs::path target = folder / "out.txt";
  writeText(target, "previous");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    std::signal(SIGTERM, SIG_DFL); // whatever the test runner inherited
    vlf::installInterruptCleanup();
    vlf::AtomicFile file(target);
    writeText(file.temporary(), "partial");
    const char started = 1;
    if (write(ready[1], &started, 1) != 1) _exit(3);
    pause(); // until the parent's SIGTERM
    _exit(4);
  }
  close(ready[1]);
  char started = 0;
  ASSERT_EQ(read(ready[0], &started, 1), 1);
  close(ready[0]);
  EXPECT_EQ(entries(), 2u); // the target and the child's temporary
  ASSERT_EQ(kill(child, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_EQ(readText(target), "previous");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFileTest, SignalRaisedInsideTheWriterRemovesAllPendingTemporaries) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGINT, SIG_DFL); // whatever the test runner inherited
    vlf::installInterruptCleanup();
    vlf::installInterruptCleanup(); // idempotent
    vlf::AtomicFile first(folder / "a.txt"), second(folder / "b.txt");
    writeText(first.temporary(), "partial");
    writeText(second.temporary(), "partial");
    raise(SIGINT);
    _exit(4);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(AtomicFileTest, AnIgnoredSignalStaysIgnored) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGINT, SIG_IGN); // as nohup or a background job would start us
    vlf::installInterruptCleanup();
    raise(SIGINT);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

} // namespace
