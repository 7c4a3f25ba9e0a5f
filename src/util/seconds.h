#pragma once
// The one clock of the times vlf reports (build phases, renders, moves,
// benchmarks): steady wall-clock time, in seconds.
#include <chrono>

namespace vlf {

using SteadyClock = std::chrono::steady_clock;

inline double secondsSince(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

} // namespace vlf
