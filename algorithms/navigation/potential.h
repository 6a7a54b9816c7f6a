// The navigation potential of eqs. 2.2-2.5 and the bearing of its negative gradient, alpha_nu.
//
//   phi = sigma_d(sigma(phi_hat)),  phi_hat = gamma^k / beta,  sigma(x) = x / (1 + x),
//   sigma_d(x) = x^(1/k)
// sigma and sigma_d are increasing, so -grad(phi) has the bearing of -grad(ln phi_hat) =
// -(k grad ln gamma - grad ln beta), which is what is evaluated (k weighs the goal term against
// the obstacle term, as in Rimon and Koditschek's navigation functions the thesis builds on).
//
// Goal term, eq. 2.4 with the errata fix (non-negative heading deviation):
//   gamma = |c - w|^2 (eta1 + eta2 h),  h = 1 - cos(atan2(w - c) - theta)
// h is 0 when the robot approaches w along theta and 2 when it comes from the opposite side, so
// the field bends the approach into the goal heading.
//   grad ln gamma = 2 (c - w) / |c - w|^2 + eta2 sin(b - theta) (dy, -dx) / (|d|^2 (eta1+eta2 h))
// with d = w - c = (dx, dy), b = atan2(dy, dx).
//
// Obstacle term, eq. 2.5 in log space with the errata fix: ln beta = sum_o ln(s_o / (s_o + S))
// with s_o = |c - o|^2 - (rho + rho_o + margin)^2 and S = influence^2. Each factor tends to 1
// (its log to 0) far from the obstacle, so the product neither under- nor overflows and far
// obstacles drop out smoothly (those with s_o > 25 S are skipped).
//   grad ln beta = sum_o 2 (c - o) S / (s_o (s_o + S))
// s_o <= 0 is inside, where the potential is undefined: blocked. The way out is the shortest way
// out of the deepest disk; beyond the thesis, when that goes deeper into another disk the robot
// is in, the nearest bearing that deepens none (within pi/2 of each one's outward normal c - o),
// so a robot started in a nook between a wall and a chair leaves along the wall instead of
// pushing into the chair; when no bearing is such (wedged between opposite sides), the shortest
// way out of the deepest.
#pragma once

#include <optional>
#include <span>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct PotentialParams {
  double eta1 = 1.0;
  double eta2 = 1.0;
  double k = 4.0;
  double robot_radius_m = 0.177;
  double margin_m = 0.05;     // added to rho + rho_o
  double influence_m = 0.15;  // S = influence^2
};

// The config keys of PotentialParams (algorithms/param_table.h).
inline ParamRows<PotentialParams> PotentialParamRows() {
  static const ParamRow<PotentialParams> kRows[] = {
      {"nav.k", &PotentialParams::k, 0.1, 100.0, "", "goal weight against the obstacles (eq. 2.3)"},
      {"nav.eta1", &PotentialParams::eta1, 0.0, 100.0, "", "eta_1 of eq. 2.4"},
      {"nav.eta2", &PotentialParams::eta2, 0.0, 100.0, "", "eta_2 of eq. 2.4"},
      {"nav.margin_m", &PotentialParams::margin_m, 0.0, 1.0, "m",
       "kept beyond robot radius + disk radius by the potential (and the guide)"},
      {"nav.influence_m", &PotentialParams::influence_m, 0.01, 5.0, "m",
       "obstacle influence scale of the potential"},
  };
  return kRows;
}

struct GradientResult {
  double bearing_rad = 0.0;  // alpha_nu, the bearing of -grad phi
  bool blocked = false;      // c is inside an obstacle's (inflated) disk
};

// alpha_nu at position (x, y) for waypoint (w, theta) among `obstacles` (same frame).
GradientResult NegativeGradientBearing(double x_m, double y_m, const Pose2d& waypoint,
                                       std::span<const Disk> obstacles,
                                       const PotentialParams& params);

// ln(phi_hat) at (x, y); +infinity inside an obstacle. For tests and pictures.
double LogPhiHat(double x_m, double y_m, const Pose2d& waypoint, std::span<const Disk> obstacles,
                 const PotentialParams& params);

}  // namespace toponav::algorithms
