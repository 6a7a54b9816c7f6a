// Local decisions (thesis section 3.5): the movement directions of a base point x_k and their
// utilities.
//
// 1. Candidates (3.5.1). For each unexplored direction b_m in U_k seen from x_k: an obstructed
//    one gives f_1 in [f_m1 + eps_-, f_m1 + eps_+] when its far side is counter-clockwise
//    (rho(b^-) < rho(b^+)), else [f_m1 - eps_+, f_m1 - eps_-]; an open one gives its segment.
//    An entry seen from another base point gives the directions within tau_u / 2 of the bearing
//    to its centre.
// 2. Exploredness: a candidate f_1 is explored (kappa = 0) when
//    - its depth is too short to take one step: rho_l(b) < rho_r + tau_s. (The thesis says "depth
//      closer than rho_0 + tau_max", which would leave only open directions; indoors nearly every
//      depth is below tau_max, so we read it as "no room for a step".)
//    - the overlap test (the errata's reading of Upsilon): for some n in 1..floor(tau_max/tau_s),
//      the point c_k + n tau_s (cos, sin)(f_1) lies within n tau_p of an earlier base point, i.e.
//      (1/n) min_x' |c_k + n tau_s u - c'| < tau_p, with tau_p < tau_s.
//    - it lies within tau_u / 2 of a direction already taken from this base point (beyond the
//      thesis: a move that ended where it began must not be chosen again).
//    What is left is the binarized bubble surface B'(x_k) of eq. 3.8.
// 3. Connected components A_ki of B' (circular); a component narrower than tau_l is dropped (no
//    passage), one wider than tau_u is cut into equal parts no wider than tau_u; each gives the
//    direction u(A) = the mean of its bins' directions. A direction whose first step tau_s + rho_r
//    is not clear of every return by rho_r + clearance is dropped (the passage check); the
//    direction's free depth is the length of that clear passage, so a move never runs past a
//    door jamb that the ray itself grazes by. In the last pass (DecisionPass::kShortStep) the
//    first step need only be short_step_m (a robot started in clutter, whose every tau_s step
//    grazes a chair, still gets out). Beyond the
//    thesis: the piece's directions every sample_step_rad are tried too, and u(A) is the passable
//    one of highest utility (the mean of a wide piece that holds a door points at a wall).
// 4. Utility (3.5.2, eqs. 3.9-3.10): xi(A) = sum of psi(b_m) over the entries of U_k whose
//    centre is visible from x' = x_k + tau_s u(A), in the optimistic bubble at x'. A direction of
//    zero utility (below min_utility_m) is not a movement direction.
// Buffers are sized at construction; Decide does not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/exploration/view_directions.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

// The explorer's passes (vantage_explorer.h): the thesis's decision, then without the overlap
// test, then also with a short first step; each is tried only when the one before found no
// direction at any base point.
enum class DecisionPass : uint8_t { kFull = 0, kNoOverlap = 1, kShortStep = 2 };

struct LocalParams {
  double eps_minus_rad = 0.0;               // eps_-
  double eps_plus_rad = 90.0 * kRadPerDeg;  // eps_+ (<= pi / 2)
  double tau_s_m = 2.0;                     // step
  double tau_p_m = 1.8;                     // overlap threshold, < tau_s
  double tau_l_rad = 5.0 * kRadPerDeg;
  double tau_u_rad = 45.0 * kRadPerDeg;
  double robot_radius_m = 0.18;
  double clearance_m = 0.08;  // kept from every return by the passage check
  // Beyond the thesis: a direction whose utility is below this (metres of psi) is not a
  // movement direction (the thesis keeps any xi > 0; a sliver of a gap is not worth a node).
  double min_utility_m = 1.0;
  // Beyond the thesis: directions of a piece tried for u(A) besides its mean.
  double sample_step_rad = 3.0 * M_PI / 180.0;
  // Beyond the thesis: the first step the passage check asks for in the last pass (instead of
  // tau_s).
  double short_step_m = 0.6;
};

// The config keys of LocalParams (algorithms/param_table.h).
inline ParamRows<LocalParams> LocalParamRows() {
  static const ParamRow<LocalParams> kRows[] = {
      {"explore.tau_s_m", &LocalParams::tau_s_m, 0.1, 20.0, "m", "the step (section 3.7)"},
      {"explore.tau_p_m", &LocalParams::tau_p_m, 0.01, 20.0, "m",
       "the overlap threshold (below explore.tau_s_m; the thesis's 1.9 m)"},
      {"explore.eps_minus_deg", &LocalParams::eps_minus_rad, 0.0, 90.0, "deg", "eps_-", kRadPerDeg},
      {"explore.eps_plus_deg", &LocalParams::eps_plus_rad, 0.0, 90.0, "deg", "eps_+", kRadPerDeg},
      {"explore.tau_l_deg", &LocalParams::tau_l_rad, 0.1, 180.0, "deg", "tau_l", kRadPerDeg},
      {"explore.tau_u_deg", &LocalParams::tau_u_rad, 1.0, 360.0, "deg", "tau_u", kRadPerDeg},
      {"explore.min_utility_m", &LocalParams::min_utility_m, 0.0, 1000.0, "m",
       "a direction whose utility xi is below this is no movement direction"},
      {"explore.short_step_m", &LocalParams::short_step_m, 0.05, 20.0, "m",
       "the first step the first base point's last pass asks for"},
  };
  return kRows;
}

struct MoveDirection {
  double bearing_rad = 0.0;  // u(A), place frame
  double utility = 0.0;      // xi(A)
  double free_m = 0.0;  // the depth of the clear passage along it (a wall-distance: centre travel +
                        // rho_r + clearance)
};

class LocalDecider {
 public:
  LocalDecider(const BubbleParams& bubble, const LocalParams& params);
  // The movement directions of base point `base` (pose `x`, bubble `b`), best first, into *out
  // (cleared; at most its capacity). `unexplored` is U_k, `bases` every base point so far (the
  // overlap test skips `base` itself), `taken` the directions already taken from it. Without
  // kFull the Upsilon test is skipped, and with kShortStep the passage check asks for
  // short_step_m instead of tau_s (the explorer's later passes, vantage_explorer.h).
  size_t Decide(const LaserBubble& b, const Pose2d& x, uint32_t base,
                std::span<const ViewDirection> unexplored, std::span<const Pose2d> bases,
                std::span<const double> taken, std::vector<MoveDirection>* out,
                DecisionPass pass = DecisionPass::kFull);
  // xi for a move from `x` (bubble `b`) along `bearing_rad`, as in step 4.
  double Utility(const LaserBubble& b, const Pose2d& x, double bearing_rad,
                 std::span<const ViewDirection> unexplored);
  // The hypothetical base point x' = x + tau_s (cos, sin)(bearing), heading the bearing
  // (eq. 3.10).
  Pose2d StepFrom(const Pose2d& x, double bearing_rad) const {
    return {x.x_m + params_.tau_s_m * std::cos(bearing_rad),
            x.y_m + params_.tau_s_m * std::sin(bearing_rad), bearing_rad};
  }
  // Counts a move along `bearing_rad` as an attempt at every entry it expects to see (S(A, x) of
  // eq. 3.10).
  void CountAttempts(const LaserBubble& b, const Pose2d& x, double bearing_rad,
                     std::span<ViewDirection> unexplored);
  // The binarized surface of the last Decide (eq. 3.8), for tests and pictures.
  const std::vector<uint8_t>& kappa() const { return kappa_; }
  const LocalParams& params() const { return params_; }

 private:
  void MarkCandidates(const LaserBubble& b, const Pose2d& x, uint32_t base,
                      std::span<const ViewDirection> unexplored);
  void MarkRange(const LaserBubble& b, double from_rad, double to_rad);
  bool Explored(const LaserBubble& b, const Pose2d& x, uint32_t base, int bin,
                std::span<const Pose2d> bases, std::span<const double> taken,
                bool overlap_test) const;
  // How far along the bearing a disk of radius rho_r + clearance can go before it touches a
  // return (the free depth of the passage, not of the ray).
  double ClearLength(const LaserBubble& b, double bearing_robot_rad) const;
  void AddComponent(const LaserBubble& b, const Pose2d& x, int first, int len, double step_m,
                    std::span<const ViewDirection> unexplored, std::vector<MoveDirection>* out);

  BubbleParams bubble_params_;
  LocalParams params_;
  std::vector<uint8_t> kappa_;
  LaserBubble moved_;  // the optimistic bubble at x'
};

}  // namespace toponav::algorithms
