// svs/core/clock.h — the one monotonic clock every module timestamps with.
#pragma once

#include <chrono>

namespace svs {

using Clock = std::chrono::steady_clock;
using TimePoint = Clock::time_point;
using Duration = std::chrono::duration<double>;  // seconds, double

inline double seconds_between(TimePoint a, TimePoint b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace svs
