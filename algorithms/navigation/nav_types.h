// What a navigation controller (reactive or A* + DWA) returns each cycle.
#pragma once

#include <cstdint>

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
// within tau_alpha. Shared by both controllers so that they are judged by the same rule.
struct ArrivalParams {
  double tau_c_m = 0.10;
  double tau_alpha_rad = 0.03;
  double align_gain = 2.0;  // omega = gain * heading error, clamped to omega_max
  double omega_min_radps = 0.15;
};

}  // namespace toponav::algorithms
