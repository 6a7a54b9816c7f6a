// Differential-drive odometry from wrapping wheel encoders (protocols.md, "Wrap-around and
// odometry"), optionally with the heading taken from the gyro as kobuki_ros does.
//
//   delta ticks = (int16)((current - last) & 0xFFFF)   (valid while |delta| < 32768)
//   dL, dR = ticks * m_per_tick;  ds = (dL + dR) / 2;  dyaw = (dR - dL) / b
//   x += ds cos(yaw + dyaw / 2);  y += ds sin(yaw + dyaw / 2);  yaw += dyaw
// With the gyro, dyaw is the change of the gyro angle instead (relative to the first reading),
// less the gyro's bias b times dt.
//
// Beyond kobuki_ros: the bias is estimated at rest (a zero-velocity update). While neither wheel
// has moved for rest_settle_s, the gyro's change is bias and noise, and
//   b += (dgyro - b dt) / min(tau, T_rest)
// with T_rest the rest time seen so far: the mean rate at rest until tau, then an exponential
// average with time constant tau that follows a slowly drifting bias. (A gyro bias of 0.05 deg/s,
// uncorrected, turns the heading by 9 degrees over a 3-minute excursion between vantage points.)
#pragma once

#include <cstdint>
#include <optional>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct WheelOdometryParams {
  double wheel_base_m = 0.230;
  double m_per_tick = 8.5292e-5;
  bool use_gyro_heading = true;
  double gyro_bias_tau_s = 60.0;  // the at-rest bias average's time constant (0: no estimate)
  double rest_settle_s = 0.1;     // wheels still this long before the gyro counts as at rest
};

// The config keys of WheelOdometryParams (algorithms/param_table.h).
inline ParamRows<WheelOdometryParams> WheelOdometryParamRows() {
  static const ParamRow<WheelOdometryParams> kRows[] = {
      {"robot.wheel_base_m", &WheelOdometryParams::wheel_base_m, 0.05, 2.0, "m",
       "distance between the wheels' contact points"},
      {"robot.use_gyro_heading", &WheelOdometryParams::use_gyro_heading, 0, 0, "",
       "heading from the gyro instead of the wheels' difference"},
      {"robot.gyro_bias_tau_s", &WheelOdometryParams::gyro_bias_tau_s, 0.0, 1e5, "s",
       "time constant of the gyro bias learned at rest (0: not learned)"},
  };
  return kRows;
}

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
  double gyro_bias_radps() const { return bias_radps_; }

 private:
  WheelOdometryParams params_;
  OdometryEstimate estimate_;
  bool initialised_ = false;
  uint16_t last_left_ = 0;
  uint16_t last_right_ = 0;
  double last_gyro_rad_ = 0.0;
  bool have_gyro_ = false;
  double still_s_ = 0.0;  // how long neither wheel has moved
  double bias_radps_ = 0.0;
  double rest_used_s_ = 0.0;
};

}  // namespace toponav::algorithms
