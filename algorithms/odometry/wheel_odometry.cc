#include "algorithms/odometry/wheel_odometry.h"

#include <cmath>

namespace toponav::algorithms {

const OdometryEstimate& WheelOdometry::Update(uint16_t left_ticks, uint16_t right_ticks,
                                              std::optional<double> gyro_angle_rad, double dt_s) {
  const bool gyro_ok = gyro_angle_rad.has_value() && std::isfinite(*gyro_angle_rad);
  if (!initialised_) {
    initialised_ = true;
    last_left_ = left_ticks;
    last_right_ = right_ticks;
    if (gyro_ok) {
      last_gyro_rad_ = *gyro_angle_rad;
      have_gyro_ = true;
    }
    return estimate_;
  }
  const double dl = TickDelta(left_ticks, last_left_) * params_.m_per_tick;
  const double dr = TickDelta(right_ticks, last_right_) * params_.m_per_tick;
  last_left_ = left_ticks;
  last_right_ = right_ticks;
  const double ds = 0.5 * (dl + dr);
  const bool still = dl == 0.0 && dr == 0.0;
  still_s_ = still ? still_s_ + std::max(0.0, dt_s) : 0.0;
  double dyaw = (dr - dl) / params_.wheel_base_m;
  if (params_.use_gyro_heading && gyro_ok) {
    if (have_gyro_) {
      const double dgyro = WrapAngle(*gyro_angle_rad - last_gyro_rad_);
      if (params_.gyro_bias_tau_s > 0.0 && still_s_ > params_.rest_settle_s && dt_s > 0.0) {
        rest_used_s_ += dt_s;
        bias_radps_ +=
            (dgyro - bias_radps_ * dt_s) / std::min(params_.gyro_bias_tau_s, rest_used_s_);
      }
      dyaw = dgyro - bias_radps_ * std::max(0.0, dt_s);
    }
    last_gyro_rad_ = *gyro_angle_rad;
    have_gyro_ = true;
  }
  Pose2d& p = estimate_.pose;
  p.x_m += ds * std::cos(p.yaw_rad + 0.5 * dyaw);
  p.y_m += ds * std::sin(p.yaw_rad + 0.5 * dyaw);
  p.yaw_rad = WrapAngle(p.yaw_rad + dyaw);
  if (dt_s > 0.0) {
    estimate_.v_mps = ds / dt_s;
    estimate_.omega_radps = dyaw / dt_s;
  }
  return estimate_;
}

}  // namespace toponav::algorithms
