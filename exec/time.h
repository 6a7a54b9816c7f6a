// Time in the executive: std::chrono nanoseconds since the start of the schedule (int64 ns).
#pragma once

#include <chrono>
#include <cstdint>

namespace toponav::exec {

using Duration = std::chrono::nanoseconds;

constexpr Duration Milliseconds(int64_t ms) { return std::chrono::milliseconds(ms); }
constexpr Duration Microseconds(int64_t us) { return std::chrono::microseconds(us); }
constexpr double ToSeconds(Duration d) { return static_cast<double>(d.count()) * 1e-9; }
constexpr double ToMicroseconds(Duration d) { return static_cast<double>(d.count()) * 1e-3; }
constexpr Duration Seconds(double s) { return Duration(static_cast<int64_t>(s * 1e9)); }

// Whole minor frames of `frame_ms` in `d` (rounded down), at least one: the one place where a
// rate or a timeout becomes a frame count, so nothing assumes 20 ms frames.
constexpr int FramesIn(Duration d, int frame_ms) {
  const int64_t frames = d.count() / (int64_t{frame_ms} * 1000000);
  return frames < 1 ? 1 : static_cast<int>(frames);
}

}  // namespace toponav::exec
