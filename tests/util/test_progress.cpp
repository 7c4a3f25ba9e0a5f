#include "util/progress.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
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

// Time as the test sets it; `tick` is added at every reading (0: it stands
// still between the test's own steps). Safe to read from several threads.
class TestClock {
public:
  explicit TestClock(std::chrono::nanoseconds tick = {}) : tick_(tick.count()) {}
  void advance(std::chrono::nanoseconds by) { ticks_ += by.count(); }
  vlf::Progress::Clock clock() {
    return [this] { return vlf::Progress::TimePoint(std::chrono::nanoseconds(ticks_.fetch_add(tick_))); };
  }

private:
  std::atomic<std::int64_t> ticks_{0};
  const std::int64_t tick_;
};

// `steps` steps of `count` units of work, each taking `each` on `time`.
void work(vlf::Progress& progress, TestClock& time, int steps, std::chrono::nanoseconds each, std::size_t count = 1) {
  for (int i = 0; i < steps; ++i) {
    time.advance(each);
    progress.advance(count);
  }
}

TEST(Progress, ObserverHearsOncePerRedrawIntervalFromZeroToOne) {
  TestClock time;
  std::vector<double> fractions;
  {
    vlf::Progress progress("trace", 40 * 1000, "rays", true, [&](double fraction) { fractions.push_back(fraction); },
                           time.clock());
    for (int step = 1; step <= 40; ++step) {
      progress.advance(999);
      time.advance(100ms);
      progress.advance(1);
      // Work between redraws, however much, is not reported.
      time.advance(99ms);
      progress.advance(0);
    }
    time.advance(1ms);
  }
  // The start, one report per 100 ms at each step's last ray, and the end.
  ASSERT_EQ(fractions.size(), 42u);
  EXPECT_EQ(fractions.front(), 0.0);
  for (int step = 1; step <= 40; ++step) EXPECT_DOUBLE_EQ(fractions[step], step / 40.0) << "step " << step;
  EXPECT_EQ(fractions.back(), 1.0);
}

TEST(Progress, ObserverSeesNonDecreasingFractionsFromSeveralThreads) {
  // Every reading of the clock moves it on by 1 ms: a redraw is due every
  // 100 advances, the threads racing for each.
  TestClock time(1ms);
  std::mutex mutex;
  std::vector<double> fractions;
  std::size_t reportsAtFinish = 0;
  {
    vlf::Progress progress("trace", 4 * 40 * 1000, "rays", true, [&](double fraction) {
      std::lock_guard lock(mutex);
      fractions.push_back(fraction);
    }, time.clock());
    std::vector<std::thread> workers;
    for (int t = 0; t < 4; ++t)
      workers.emplace_back([&] {
        for (int ray = 0; ray < 40 * 1000; ++ray) progress.advance();
      });
    for (auto& worker : workers) worker.join();
    progress.finish();
    reportsAtFinish = fractions.size();
    progress.finish();
  }
  EXPECT_EQ(fractions.size(), reportsAtFinish) << "finish() again, and the destructor's, must not report";
  // 160 s of the clock: about 1600 redraws are due, but how many happen
  // depends on the threads' interleaving (the clock runs on while one draws),
  // so only reports during the work are required; the redraw rule itself is
  // the single-threaded test's.
  ASSERT_GE(fractions.size(), 3u);
  EXPECT_EQ(fractions.front(), 0.0);
  EXPECT_EQ(fractions.back(), 1.0);
  for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_LE(fractions[i - 1], fractions[i]) << "report " << i;
}

TEST(Progress, FastWorkPrintsOnlyTheFinalLine) {
  CapturedStderr captured;
  TestClock time;
  {
    vlf::Progress progress("trace", 1000000, "rays", false, {}, time.clock());
    work(progress, time, 1000, 90us, 1000);
  }
  const auto lines = captured.stop();
  ASSERT_EQ(lines.size(), 1u) << joined(lines);
  EXPECT_EQ(lines[0], "trace: done, 1.00M rays in 0.1s (11.1M rays/s)");
}

TEST(Progress, SlowWorkPrintsSparseLinesThenTheTotal) {
  CapturedStderr captured;
  TestClock time;
  {
    vlf::Progress progress("bake", 100, "voxels", false, {}, time.clock());
    work(progress, time, 100, 25ms);
  }
  // 2.5 s of work: a line once 2 s have passed, then the total.
  EXPECT_EQ(joined(captured.stop()), "bake: 80% (80 of 100 voxels, 40 voxels/s, 0.5s left)\n"
                                     "bake: done, 100 voxels in 2.5s (40 voxels/s)\n");
}

TEST(Progress, PlainLinesComeAtMostOncePerTenthAndOncePerTwoSeconds) {
  CapturedStderr captured;
  TestClock time;
  {
    vlf::Progress progress("bake", 1000, "voxels", false, {}, time.clock());
    // A tenth of the work in 1 s: a line every 2 s, at 20% and 40%.
    work(progress, time, 400, 10ms);
    // Then a tenth in 100 s: a line once that tenth is done, at 50%.
    work(progress, time, 150, 1s);
  }
  // Counts under 1000 are whole: 500 in 104 s is "5 voxels/s".
  EXPECT_EQ(joined(captured.stop()), "bake: 20% (200 of 1.00k voxels, 100 voxels/s, 8.0s left)\n"
                                     "bake: 40% (400 of 1.00k voxels, 100 voxels/s, 6.0s left)\n"
                                     "bake: 50% (500 of 1.00k voxels, 5 voxels/s, 1m44s left)\n"
                                     "bake: stopped at 55%, 550 voxels in 2m34s (4 voxels/s)\n");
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
