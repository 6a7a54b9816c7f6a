// Differential-drive odometry from wrapping wheel encoders (protocols.md, "Wrap-around and
// odometry"), optionally with the heading taken from the gyro as kobuki_ros does.
//
//   delta ticks = (int16)((current - last) & 0xFFFF)   (valid while |delta| < 32768)
//   dL, dR = ticks * m_per_tick;  ds = (dL + dR) / 2;  dyaw = (dR - dL) / b
//   x += ds cos(yaw + dyaw / 2);  y += ds sin(yaw + dyaw / 2);  yaw += dyaw
// With the gyro, dyaw is the change of the gyro angle instead (relative to the first reading).
#pragma once

#include <cstdint>
#include <optional>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

struct WheelOdometryParams {
  double wheel_base_m = 0.230;
  double m_per_tick = 8.5292e-5;
  bool use_gyro_heading = true;
};

struct OdometryEstimate {
  Pose2d pose;
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

class WheelOdometry {
 public:
  explicit WheelOdometry(const WheelOdometryParams& params) : params_(params) {}

  // Signed tick difference across the 16-bit wrap.
  static int TickDelta(uint16_t current, uint16_t last) {
    return static_cast<int16_t>(static_cast<uint16_t>(current - last));
  }

  // Integrates one feedback sample taken dt_s after the previous one. The first call only
  // latches the encoders (and the gyro's zero).
  const OdometryEstimate& Update(uint16_t left_ticks, uint16_t right_ticks,
                                 std::optional<double> gyro_angle_rad, double dt_s);
  const OdometryEstimate& estimate() const { return estimate_; }

 private:
  WheelOdometryParams params_;
  OdometryEstimate estimate_;
  bool initialised_ = false;
  uint16_t last_left_ = 0;
  uint16_t last_right_ = 0;
  double last_gyro_rad_ = 0.0;
  bool have_gyro_ = false;
};

}  // namespace toponav::algorithms
