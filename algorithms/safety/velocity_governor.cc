#include "algorithms/safety/velocity_governor.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

const char* ToString(StopReason reason) {
  switch (reason) {
    case StopReason::kNone:
      return "none";
    case StopReason::kHazard:
      return "hazard";
    case StopReason::kStaleCommand:
      return "stale_command";
    case StopReason::kStaleBase:
      return "stale_base";
    case StopReason::kInvalidCommand:
      return "invalid_command";
    case StopReason::kStaleLaser:
      return "stale_laser";
    case StopReason::kObstacle:
      return "obstacle";
  }
  return "unknown";
}

double HoldClearance(double stop_distance_m, double v_mps, double max_accel_mps2) {
  const double v0 = std::max(v_mps, 0.0);
  return stop_distance_m + v0 * v0 / (2.0 * max_accel_mps2);
}

GovernorOutput GovernVelocity(const GovernorInput& in, const GovernorOutput& previous,
                              const GovernorLimits& limits, double dt_s) {
  GovernorOutput out;
  if (in.hazard) {
    out.reason = StopReason::kHazard;
    return out;  // zero now: a ramp would keep pushing into what we hit
  }
  if (in.base_age_s > limits.base_timeout_s) {
    out.reason = StopReason::kStaleBase;
    return out;  // the base cannot be trusted to obey a ramp it does not hear
  }
  if (limits.require_laser && in.laser_age_s > limits.laser_timeout_s) {
    out.reason = StopReason::kStaleLaser;
    return out;  // blind: stop now
  }
  double target_v = 0.0;
  double target_w = 0.0;
  if (!std::isfinite(in.cmd_v_mps) || !std::isfinite(in.cmd_omega_radps)) {
    out.reason = StopReason::kInvalidCommand;
  } else if (in.cmd_age_s > limits.cmd_timeout_s) {
    out.reason = StopReason::kStaleCommand;
  } else {
    target_v = std::clamp(in.cmd_v_mps, -limits.max_speed_mps, limits.max_speed_mps);
    target_w =
        std::clamp(in.cmd_omega_radps, -limits.max_yaw_rate_radps, limits.max_yaw_rate_radps);
    // Brake when the clearance is down to the margin plus the braking distance.
    if (target_v > 0.0 &&
        in.front_clearance_m <
            HoldClearance(limits.stop_distance_m, previous.v_mps, limits.max_accel_mps2)) {
      target_v = 0.0;
      out.reason = StopReason::kObstacle;
    }
  }
  const double dv = limits.max_accel_mps2 * dt_s;
  const double dw = limits.max_yaw_accel_radps2 * dt_s;
  out.v_mps = previous.v_mps + std::clamp(target_v - previous.v_mps, -dv, dv);
  out.omega_radps = previous.omega_radps + std::clamp(target_w - previous.omega_radps, -dw, dw);
  return out;
}

double FrontClearance(const float* xs, const float* ys, size_t count, double robot_radius_m,
                      double lateral_margin_m) {
  double best = 1e9;
  for (size_t i = 0; i < count; ++i) {
    if (xs[i] <= 0.0F || std::abs(ys[i]) >= robot_radius_m + lateral_margin_m) continue;
    // Distance from the robot's round front to the point along x.
    const double half_chord = std::sqrt(
        std::max(0.0, robot_radius_m * robot_radius_m - static_cast<double>(ys[i]) * ys[i]));
    best = std::min(best, xs[i] - half_chord);
  }
  return best;
}

}  // namespace toponav::algorithms
