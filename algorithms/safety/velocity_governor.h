// The safety governor between the controller and the base (issue "HAL ..." item 7):
//   - a bumper, cliff or wheel-drop bit zeroes the velocity at once (same frame, no ramp);
//   - no fresh command for cmd_timeout_s, or base feedback older than base_timeout_s: stop;
//   - otherwise the command, clamped to the speed limits, is followed with the acceleration
//     limits: |v_k - v_{k-1}| <= a_max dt, |w_k - w_{k-1}| <= alpha_max dt.
#pragma once

#include <cstdint>

namespace toponav::algorithms {

enum class StopReason : uint8_t {
  kNone = 0,
  kHazard = 1,  // bumper, cliff or wheel drop
  kStaleCommand = 2,
  kStaleBase = 3,
  kInvalidCommand = 4,  // NaN or inf
};

const char* ToString(StopReason reason);

struct GovernorLimits {
  double max_speed_mps = 0.7;
  double max_yaw_rate_radps = 3.14159;
  double max_accel_mps2 = 0.5;
  double max_yaw_accel_radps2 = 3.5;
  double cmd_timeout_s = 0.6;
  double base_timeout_s = 0.1;
};

struct GovernorInput {
  double cmd_v_mps = 0.0;
  double cmd_omega_radps = 0.0;
  double cmd_age_s = 1e9;   // time since the command was published (large when never)
  double base_age_s = 1e9;  // time since the last base feedback
  bool hazard = false;
};

struct GovernorOutput {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  StopReason reason = StopReason::kNone;
};

GovernorOutput GovernVelocity(const GovernorInput& in, const GovernorOutput& previous,
                              const GovernorLimits& limits, double dt_s);

}  // namespace toponav::algorithms
