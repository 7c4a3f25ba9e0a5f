#pragma once
// Progress of long work: on a terminal a bar with rate and time left; when
// stderr is not a terminal, sparse plain lines. Observers (a VTK filter's
// ProgressEvent) receive the fraction done. Thread-safe. The clock is
// injectable so that tests drive time instead of sleeping.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace vlf {

class Progress {
public:
  using Observer = std::function<void(double fraction)>;
  using TimePoint = std::chrono::steady_clock::time_point;
  // Must be callable from several threads at once.
  using Clock = std::function<TimePoint()>;
  static TimePoint steadyNow() { return std::chrono::steady_clock::now(); }

  // quiet: report to the observer only, print nothing.
  Progress(std::string label, std::size_t total, std::string unit = "items", bool quiet = false, Observer observer = {},
           Clock clock = steadyNow);
  ~Progress();
  void advance(std::size_t count = 1);
  void finish();
  // Set by the observer to stop the work; checked by the work loops.
  bool aborted() const { return aborted_.load(); }
  void abort() { aborted_ = true; }

private:
  void draw(std::size_t done, bool final);
  std::string label_, unit_;
  std::size_t total_;
  bool quiet_, tty_;
  Observer observer_;
  Clock clock_;
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> aborted_{false};
  std::mutex mutex_;
  // advance() compares the clock with this, without locking, before drawing.
  std::atomic<TimePoint::rep> nextDrawTicks_{0};
  TimePoint start_, lastLinePrinted_;
  double lastFractionPrinted_ = 0.0;
  bool finished_ = false;
};

} // namespace vlf
