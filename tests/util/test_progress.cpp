#include "util/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// Sends stderr (fd 2) to a file until stop(), the way a log or CI would see it.
class CapturedStderr {
public:
  CapturedStderr() : path_(fs::temp_directory_path() / ("vlf-progress-" + std::to_string(getpid()) + ".log")) {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    const int file = open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    dup2(file, STDERR_FILENO);
    close(file);
  }
  ~CapturedStderr() { stop(); }

  std::vector<std::string> stop() {
    if (saved_ >= 0) {
      std::fflush(stderr);
      dup2(saved_, STDERR_FILENO);
      close(saved_);
      saved_ = -1;
    }
    std::ifstream in(path_);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    fs::remove(path_);
    return lines;
  }

private:
  fs::path path_;
  int saved_ = -1;
};

std::string joined(const std::vector<std::string>& lines) {
  std::ostringstream out;
  for (const auto& line : lines) out << line << "\n";
  return out.str();
}

TEST(Progress, ObserverSeesNonDecreasingFractionsFromZeroToOne) {
  std::mutex mutex;
  std::vector<double> fractions;
  std::size_t reportsAtFinish = 0;
  {
    vlf::Progress progress("trace", 4 * 40 * 1000, "rays", true, [&](double fraction) {
      std::lock_guard lock(mutex);
      fractions.push_back(fraction);
    });
    std::vector<std::thread> workers;
    for (int t = 0; t < 4; ++t)
      workers.emplace_back([&] {
        for (int step = 0; step < 40; ++step) {
          for (int ray = 0; ray < 1000; ++ray) progress.advance();
          std::this_thread::sleep_for(10ms);
        }
      });
    for (auto& worker : workers) worker.join();
    progress.finish();
    reportsAtFinish = fractions.size();
    progress.finish();
  }
  EXPECT_EQ(fractions.size(), reportsAtFinish) << "finish() again, and the destructor's, must not report";
  ASSERT_GE(fractions.size(), 3u) << "expected reports while working, over about 0.4 s";
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_LE(fractions[i - 1], fractions[i]) << "report " << i;
}

TEST(Progress, FastWorkPrintsOnlyTheFinalLine) {
  CapturedStderr captured;
  {
    vlf::Progress progress("trace", 1000000, "rays");
    for (int i = 0; i < 1000; ++i) progress.advance(1000);
  }
  const auto lines = captured.stop();
  ASSERT_EQ(lines.size(), 1u) << joined(lines);
  EXPECT_NE(lines[0].find("trace: done, 1.00M rays in "), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("rays/s"), std::string::npos) << lines[0];
  EXPECT_EQ(lines[0].find('\r'), std::string::npos) << "no terminal control on a plain stream";
}

TEST(Progress, SlowWorkPrintsSparseLinesThenTheTotal) {
  CapturedStderr captured;
  {
    vlf::Progress progress("bake", 100, "voxels");
    for (int i = 0; i < 100; ++i) {
      std::this_thread::sleep_for(25ms);
      progress.advance();
    }
  }
  const auto lines = captured.stop();
  // About 2.5 s of work: lines at least 2 s apart, then the total.
  ASSERT_GE(lines.size(), 2u) << joined(lines);
  ASSERT_LE(lines.size(), 3u) << joined(lines);
  EXPECT_EQ(lines.front().rfind("bake: ", 0), 0u) << lines.front();
  EXPECT_NE(lines.front().find("% ("), std::string::npos) << lines.front();
  EXPECT_NE(lines.front().find(" left)"), std::string::npos) << lines.front();
  EXPECT_NE(lines.back().find("bake: done, 100 voxels in "), std::string::npos) << lines.back();
}

TEST(Progress, FinishingEarlySaysWhereItStopped) {
  CapturedStderr captured;
  double last = -1.0;
  {
    vlf::Progress progress("bake", 100, "voxels", false, [&](double fraction) { last = fraction; });
    progress.advance(30);
    progress.abort();
    EXPECT_TRUE(progress.aborted());
  }
  const auto lines = captured.stop();
  ASSERT_EQ(lines.size(), 1u) << joined(lines);
  EXPECT_NE(lines[0].find("stopped at 30%, 30 voxels"), std::string::npos) << lines[0];
  EXPECT_EQ(last, 1.0);
}

TEST(Progress, QuietPrintsNothing) {
  CapturedStderr captured;
  {
    vlf::Progress progress("trace", 10, "rays", true);
    progress.advance(10);
  }
  EXPECT_TRUE(captured.stop().empty());
}

} // namespace
