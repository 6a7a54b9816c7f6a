// A scanning range finder as the tasks see it (design.md, "HAL"): scans with the device's error
// codes already mapped to NaN / +inf (never 0), the step timing, and health counters.
#pragma once

#include <array>
#include <cstdint>

namespace toponav::hal {

struct LaserScan {
  static constexpr int kMaxReadings = 1081;
  uint32_t device_time_ms = 0;  // 24-bit counter latched at the first step (URG: step 0)
  double angle_min_rad = 0.0;   // angle of readings[0] in the sensor frame (CCW positive)
  double angle_increment_rad = 0.0;
  double time_increment_s = 0.0;  // time between consecutive readings
  double time_to_first_s = 0.0;   // from device_time_ms to readings[0]
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  double mount_x_m = 0.0;  // the sensor's pose in base_link (from the config)
  double mount_y_m = 0.0;
  double mount_yaw_rad = 0.0;
  int count = 0;
  // Metres; +inf = no return within range, NaN = the device reported an error for the step.
  std::array<float, kMaxReadings> ranges_m{};
};

struct LaserHealth {
  bool connected = false;
  uint64_t scans_ok = 0;
  uint64_t sum_errors = 0;
  uint64_t echo_errors = 0;
  uint64_t status_errors = 0;
  uint64_t timeouts = 0;
  uint64_t restarts = 0;       // handshakes started after a fault
  uint64_t dropped_bytes = 0;  // read but dropped: the parser's buffer was full
};

class Laser {
 public:
  virtual ~Laser() = default;
  // Reads what the port has; true and *latest filled when a complete scan arrived.
  virtual bool Poll(LaserScan* latest) = 0;
  virtual LaserHealth health() const = 0;
};

}  // namespace toponav::hal
