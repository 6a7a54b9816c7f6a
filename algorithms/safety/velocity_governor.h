// The safety governor between the controller and the base (issue "HAL ..." item 7):
//   - a bumper, cliff or wheel-drop bit zeroes the velocity at once (same frame, no ramp);
//   - no fresh command for cmd_timeout_s, or base feedback older than base_timeout_s: stop;
//   - no merged laser scan for laser_timeout_s (when lasers are required): stop;
//   - an obstacle closer than stop_distance_m ahead of the robot's front: no forward speed
//     (turning and reversing stay allowed, so the controller can get away);
//   - otherwise the command, clamped to the speed limits, is followed with the acceleration
//     limits: |v_k - v_{k-1}| <= a_max dt, |w_k - w_{k-1}| <= alpha_max dt.
#pragma once

#include <cstddef>
#include <cstdint>
#include "algorithms/param_table.h"

namespace toponav::algorithms {

enum class StopReason : uint8_t {
  kNone = 0,
  kHazard = 1,  // bumper, cliff or wheel drop
  kStaleCommand = 2,
  kStaleBase = 3,
  kInvalidCommand = 4,  // NaN or inf
  kStaleLaser = 5,
  kObstacle = 6,  // something within stop_distance_m ahead: forward speed held at 0
};

const char* ToString(StopReason reason);

struct GovernorLimits {
  double max_speed_mps = 0.7;
  double max_yaw_rate_radps = 3.14159;
  double max_accel_mps2 = 0.5;
  double max_yaw_accel_radps2 = 3.5;
  double cmd_timeout_s = 0.6;
  double base_timeout_s = 0.1;
  double laser_timeout_s = 0.3;
  bool require_laser = true;
  double stop_distance_m = 0.08;
};

// The config keys of GovernorLimits (algorithms/param_table.h).
inline ParamRows<GovernorLimits> GovernorParamRows() {
  static const ParamRow<GovernorLimits> kRows[] = {
      {"robot.max_speed_mps", &GovernorLimits::max_speed_mps, 0.0, 2.0, "m/s",
       "the base's speed limit (caps nav.v_max_mps)"},
      {"robot.max_yaw_rate_radps", &GovernorLimits::max_yaw_rate_radps, 0.0, 10.0, "rad/s",
       "the base's turn rate limit (caps nav.omega_max_radps)"},
      {"robot.max_accel_mps2", &GovernorLimits::max_accel_mps2, 0.01, 10.0, "m/s^2",
       "acceleration limit"},
      {"robot.max_yaw_accel_radps2", &GovernorLimits::max_yaw_accel_radps2, 0.01, 50.0, "rad/s^2",
       "angular acceleration limit"},
      {"safety.cmd_timeout_s", &GovernorLimits::cmd_timeout_s, 0.02, 10.0, "s",
       "a velocity command older than this stops the robot"},
      {"safety.base_timeout_s", &GovernorLimits::base_timeout_s, 0.02, 10.0, "s",
       "base feedback older than this stops the robot"},
      {"safety.laser_timeout_s", &GovernorLimits::laser_timeout_s, 0.05, 10.0, "s",
       "a merged scan older than this stops the robot (and is stale everywhere)"},
      {"safety.stop_distance_m", &GovernorLimits::stop_distance_m, 0.0, 2.0, "m",
       "margin kept ahead of the robot, plus the braking distance"},
  };
  return kRows;
}

struct GovernorInput {
  double cmd_v_mps = 0.0;
  double cmd_omega_radps = 0.0;
  double cmd_age_s = 1e9;          // time since the command was published (large when never)
  double base_age_s = 1e9;         // time since the last base feedback
  double laser_age_s = 1e9;        // time since the last merged scan
  double front_clearance_m = 1e9;  // free distance ahead of the robot's front
  bool hazard = false;
};

struct GovernorOutput {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  StopReason reason = StopReason::kNone;
};

// The band FrontClearance looks along: the robot's width plus this on each side.
inline constexpr double kFrontLateralMargin_m = 0.03;

// Free distance ahead: the smallest x - radius over points (x, y) in base_link with x > 0 and
// |y| < radius + lateral_margin_m; 1e9 when there is none.
double FrontClearance(const float* xs, const float* ys, size_t count, double robot_radius_m,
                      double lateral_margin_m);

// The front clearance below which forward speed is held at 0 for a robot moving at v_mps: the
// stop margin plus the braking distance v^2 / (2 a) (v < 0 counts as 0).
double HoldClearance(double stop_distance_m, double v_mps, double max_accel_mps2);

GovernorOutput GovernVelocity(const GovernorInput& in, const GovernorOutput& previous,
                              const GovernorLimits& limits, double dt_s);

}  // namespace toponav::algorithms
