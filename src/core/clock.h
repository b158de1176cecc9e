#pragma once
// The clock time limits are read on and reported seconds are measured with.
#include <chrono>

namespace flowfold {

using Clock = std::chrono::steady_clock;

/// Seconds elapsed on Clock from `start` to now.
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace flowfold
