#include "util/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <unistd.h>

namespace vlf {

namespace {

constexpr auto redrawInterval = std::chrono::milliseconds(100);
// Plain lines (logs, CI) should stay few: one per tenth of the work at most,
// and never closer together than this.
constexpr auto plainLineInterval = std::chrono::seconds(2);
constexpr double plainLineFractionStep = 0.1;
constexpr int barWidth = 30;

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

// Three significant digits with an SI suffix: 950, 12.3k, 1.23M.
std::string formatCount(double count) {
  static const char* suffixes[] = {"", "k", "M", "G", "T"};
  int magnitude = 0;
  while (count >= 999.5 && magnitude < 4) {
    count /= 1000.0;
    ++magnitude;
  }
  const char* pattern = magnitude == 0 || count >= 99.95 ? "%.0f" : count >= 9.995 ? "%.1f" : "%.2f";
  return format(pattern, count) + suffixes[magnitude];
}

std::string formatDuration(double seconds) {
  if (seconds < 9.95) return format("%.1fs", seconds);
  if (seconds < 59.5) return format("%.0fs", seconds);
  const long whole = std::lround(seconds);
  char text[64];
  if (whole < 3600)
    std::snprintf(text, sizeof text, "%ldm%02lds", whole / 60, whole % 60);
  else
    std::snprintf(text, sizeof text, "%ldh%02ldm", whole / 3600, whole / 60 % 60);
  return text;
}

std::string formatPercent(double fraction) { return format("%.0f%%", std::floor(fraction * 100.0)); }

// One call per line, so that lines from several processes do not interleave.
void print(const std::string& text) { std::fwrite(text.data(), 1, text.size(), stderr); }

} // namespace

Progress::Progress(std::string label, std::size_t total, std::string unit, bool quiet, Observer observer, Clock clock)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), quiet_(quiet),
      tty_(!quiet && isatty(STDERR_FILENO)), observer_(std::move(observer)), clock_(std::move(clock)), start_(clock_()),
      lastLinePrinted_(start_) {
  std::lock_guard lock(mutex_);
  draw(0, false);
  nextDrawTicks_ = (start_ + redrawInterval).time_since_epoch().count();
}

Progress::~Progress() { finish(); }

void Progress::advance(std::size_t count) {
  done_.fetch_add(count, std::memory_order_relaxed);
  const auto now = clock_().time_since_epoch().count();
  if (now < nextDrawTicks_.load(std::memory_order_relaxed)) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  nextDrawTicks_ = now + std::chrono::duration_cast<TimePoint::duration>(redrawInterval).count();
  // Loaded under the lock so that successive reports never go backwards.
  draw(done_.load(), false);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  draw(done_.load(), true);
}

void Progress::draw(std::size_t done, bool final) {
  const double completed = total_ > 0 ? std::min(1.0, double(done) / double(total_)) : 0.0;
  const double fraction = final ? 1.0 : completed;
  if (observer_) observer_(fraction);
  if (quiet_) return;

  const auto now = clock_();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const bool measurable = done > 0 && elapsed > 0.0;
  const double rate = measurable ? double(done) / elapsed : 0.0;
  const std::string rateText = measurable ? formatCount(rate) + " " + unit_ + "/s" : "";
  const std::string timeLeft =
      measurable ? formatDuration(elapsed * double(total_ - std::min(done, total_)) / double(done)) + " left" : "";
  const std::string totals = formatCount(double(done)) + " " + unit_ + " in " + formatDuration(elapsed);
  const bool complete = done >= total_;

  if (tty_) {
    const int filled = int(completed * barWidth);
    std::string line = "\r" + label_ + " [" + std::string(filled, '#') + std::string(barWidth - filled, '.') + "] " +
                       formatPercent(completed);
    if (final)
      line += " " + totals + (rateText.empty() ? "" : ", " + rateText);
    else if (measurable)
      line += " " + rateText + ", " + timeLeft;
    print(line + "\033[K" + (final ? "\n" : ""));
    return;
  }

  if (final) {
    print(label_ + ": " + (complete ? "done, " : "stopped at " + formatPercent(completed) + ", ") + totals +
          (rateText.empty() ? "" : " (" + rateText + ")") + "\n");
    return;
  }
  const bool due = completed >= lastFractionPrinted_ + plainLineFractionStep && now - lastLinePrinted_ >= plainLineInterval;
  if (!measurable || !due) return;
  lastFractionPrinted_ = completed;
  lastLinePrinted_ = now;
  print(label_ + ": " + formatPercent(completed) + " (" + formatCount(double(done)) + " of " +
        formatCount(double(total_)) + " " + unit_ + ", " + rateText + ", " + timeLeft + ")\n");
}

} // namespace vlf
