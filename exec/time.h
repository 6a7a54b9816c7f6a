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

}  // namespace toponav::exec
