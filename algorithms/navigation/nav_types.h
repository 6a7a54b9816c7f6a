// What a navigation controller (reactive or A* + DWA) returns each cycle.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

enum class NavState : uint8_t {
  kIdle = 0,      // no goal
  kDriving = 1,   // moving towards the goal
  kAligning = 2,  // at the goal position, turning to its heading
  kArrived = 3,   // |c - g| < tau_c and |alpha - alpha_g| < tau_alpha
  kBlocked = 4,   // no way forward this cycle (no path, or inside an obstacle's margin)
};

struct NavCommand {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  NavState state = NavState::kIdle;
};

// Arrival (section 2.2): position within tau_c, then turn in place to the goal heading until
// within tau_alpha. Shared by both controllers so that they are judged by the same rule. A goal
// of any heading (exploration's: the lasers see all around) arrives on its position alone.
struct ArrivalParams {
  double tau_c_m = 0.10;
  double tau_alpha_rad = 0.03;
  double align_gain = 2.0;  // omega = gain * heading error, clamped to omega_max
  double omega_min_radps = 0.15;
};

// The config keys of ArrivalParams (algorithms/param_table.h): both controllers arrive alike.
inline ParamRows<ArrivalParams> ArrivalParamRows() {
  static const ParamRow<ArrivalParams> kRows[] = {
      {"nav.tau_c_m", &ArrivalParams::tau_c_m, 0.01, 2.0, "m", "arrival: within this distance"},
      {"nav.tau_alpha_rad", &ArrivalParams::tau_alpha_rad, 0.001, 3.2, "rad",
       "arrival: and within this heading"},
  };
  return kRows;
}

// The arrival rule's state. Once within tau_c the robot aligns (until it drifts beyond 2 tau_c);
// Step then returns true with the command: turn in place, or arrived.
class ArrivalTracker {
 public:
  void Reset(bool any_heading = false) {
    aligning_ = false;
    any_heading_ = any_heading;
  }
  bool Step(const Pose2d& robot, const Pose2d& goal, const ArrivalParams& p, double omega_max,
            NavCommand* cmd) {
    const double dg = std::hypot(goal.x_m - robot.x_m, goal.y_m - robot.y_m);
    if (dg < p.tau_c_m) aligning_ = true;
    if (aligning_ && dg > 2.0 * p.tau_c_m) aligning_ = false;
    if (!aligning_) return false;
    *cmd = NavCommand{};
    if (any_heading_) {
      cmd->state = NavState::kArrived;
      return true;
    }
    const double err = WrapAngle(goal.yaw_rad - robot.yaw_rad);
    if (std::abs(err) < p.tau_alpha_rad) {
      cmd->state = NavState::kArrived;
      return true;
    }
    double w = std::clamp(p.align_gain * err, -omega_max, omega_max);
    if (std::abs(w) < p.omega_min_radps) w = std::copysign(p.omega_min_radps, err);
    cmd->omega_radps = w;
    cmd->state = NavState::kAligning;
    return true;
  }

 private:
  bool aligning_ = false;
  bool any_heading_ = false;
};

}  // namespace toponav::algorithms
