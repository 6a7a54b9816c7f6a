// Unexplored viewing directions (thesis section 3.4): what a base point's laser bubble leaves
// unseen, kept per place in one frame (the odometry frame the place was entered in).
//
//   obstructed  O_k (eqs. 3.2-3.3, lost in print): two adjacent bins b_km^- and b_km^+ whose
//               depths differ by more than the robot's width 2 rho_r (the test of eq. 3.11): a
//               passage behind the nearer return. `far_side` is +1 when the counter-clockwise
//               bin is the far one (rho(b^-) < rho(b^+)), else -1. Its centre (eq. 3.6) is
//               c_k + (rho(b^+) + rho(b^-)) / 2 * (cos, sin)(alpha_k + f_m1).
//   open        O_k^inf (eq. 3.4): a run of bins at tau_max, cut into segments no wider than
//               tau_d; each segment is one entry, its centre at tau_max along its middle.
//
// psi (eq. 3.11), the extent that weighs an entry in the utility: |rho(b^+) - rho(b^-)| for an
// obstructed direction; for an open one eq. 3.11 prints |rho(b_m) - rho(b_m+1)|, which is 0 for
// two bins at tau_max, so we read it as the segment's chord at tau_max (2 tau_max sin(w / 2)).
//
// An entry is explored (moves from U_k to V_k, eq. 3.5) when its centre is visible (eq. 3.7) from
// a later base point; see vantage_explorer.h.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

enum class ViewKind : uint8_t { kObstructed = 0, kOpen = 1 };

struct ViewDirection {
  ViewKind kind = ViewKind::kObstructed;
  uint32_t base = 0;         // the base point that saw it
  double bearing_rad = 0.0;  // from that base point, in the place's frame
  double cx_m = 0.0;         // the centre (eq. 3.6), place frame
  double cy_m = 0.0;
  double extent_m = 0.0;        // psi (eq. 3.11)
  double half_width_rad = 0.0;  // open: half the segment's width
  int8_t far_side = 0;          // obstructed: +1 far side counter-clockwise, -1 clockwise
  uint8_t attempts = 0;         // moves chosen for it (vantage_explorer.h gives up after a few)
};

struct ViewParams {
  double robot_radius_m = 0.18;          // rho_r
  double tau_d_rad = 45.0 * kRadPerDeg;  // the widest open segment (the thesis's)
};

// The config keys of ViewParams (algorithms/param_table.h).
inline ParamRows<ViewParams> ViewParamRows() {
  static const ParamRow<ViewParams> kRows[] = {
      {"explore.tau_d_deg", &ViewParams::tau_d_rad, 1.0, 180.0, "deg",
       "the widest open segment (eq. 3.4)", kRadPerDeg},
  };
  return kRows;
}

// Appends the obstructed and open directions of `bubble` at base point `base_pose` (index
// `base`) to *out, never beyond its capacity (so that a reserved vector does not allocate);
// returns how many were added.
size_t ExtractViews(const LaserBubble& bubble, const Pose2d& base_pose, uint32_t base,
                    const ViewParams& params, std::vector<ViewDirection>* out);

}  // namespace toponav::algorithms
