#pragma once
// Time in nodsim is an integer count of nanoseconds. Robot code receives it
// in message stamps and never reads a clock of its own.
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace drivers {

using TimeNs = std::int64_t;  // nanoseconds since the start of the run

inline constexpr TimeNs kNsPerSecond = 1'000'000'000;
inline constexpr TimeNs kNsPerMillisecond = 1'000'000;

// Rounds to the nearest nanosecond, so 0.01332 s is exactly 13'320'000 ns.
inline TimeNs seconds_to_ns(double seconds) {
  const double ns = std::round(seconds * 1e9);
  if (!std::isfinite(ns) || std::fabs(ns) > 9.0e18) {
    throw std::out_of_range("seconds_to_ns: time out of the int64 nanosecond range");
  }
  return static_cast<TimeNs>(ns);
}

inline double ns_to_seconds(TimeNs ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace drivers
