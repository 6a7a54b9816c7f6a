// Exploration of a place by vantage points (thesis sections 3.3-3.6): the global decisions that
// drive the local ones (local_decisions.h) from base point to base point.
//
// At rest at a base point x_k the robot looks around (its laser bubble, eq. 3.1) and evolves the
// unexplored directions U_k = (U_{k-1} minus V_k) + O_k + O_k^inf (section 3.4): an earlier
// entry whose centre is visible from x_k (eq. 3.7) is explored (V_k, eq. 3.5); a new entry
// whose centre an earlier base point already saw is explored at once (beyond the thesis, which
// would otherwise chase what it has seen). Only base points explore entries: one seen from the
// track alone would leave what lies beyond it with no entry of its own (we tried: exploration
// then ended early, U_k empty with rooms unseen). Then, in the thesis's order (section 3.6):
//   - U_k empty: full coverage, the mission ends (ExploreEnd::kCovered);
//   - else the movement direction of maximal utility xi (eq. 3.9) is taken: the robot drives
//     along u(A*) until a new vantage point, which is where
//       (a) visual connectivity to x_k is lost, v(c(t); x_k) = 0,
//       (b) the way is blocked (the navigator ended the move: arrived at the end of the free
//           depth along u, or failed), or
//       (c) no coverage is expected from going on: no entry of U_k hidden from x(t) would be
//           visible one step tau_s further, and the depth ahead is not open;
//     it stops, settles, and x(t) becomes x_{k+1} (unless it is within min_move_m of x_k: then
//     the direction is spent and the robot decides again at x_k);
//   - no movement direction left: back-trace to the base point it came from (x_{k-1}) and
//     decide there again. Beyond the thesis: when x_{k-1} has none either, to the nearest base
//     point that has one (not the whole chain back, one base point at a time), searched at
//     search_per_step base points per Step so that no step overruns the task's budget. When none
//     has, a second pass drops the overlap test (it can exclude the only way to what is left: a
//     corridor opening beyond an earlier base point); at the first base point, a third pass also
//     asks the passage check for a short first step only (short_step_m, not tau_s: a start in a
//     cluttered passage, where every 2 m step grazes a chair); when no base point has one even
//     then, it ends (ExploreEnd::kNoDirection, U_k's entries counted as unreachable).
// A return that ends away from its base point (the navigator gave up) settles where the robot
// is, so that the next decision is made from a bubble the robot stands in; a base point that
// max_attempts returns did not reach is no longer a back-trace target.
// Three more ends, beyond the thesis: stall_bases base points in a row that explored nothing of
// U_k (kStalled: what is left cannot be seen from where the robot can go), no new base point for
// no_progress_s (a closed door, a blocked
// corridor: ExploreEnd::kTimeout) and the base-point memory full (ExploreEnd::kCapacity).
// "Still in the same place?" (section 3.6, place detection) is the seam SamePlace(), true until
// place detection plugs in; a vantage point that fails it would send the robot back to x_k.
// Everything is in one frame, the place's (odometry). Buffers are sized at construction; Step
// does not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/exploration/local_decisions.h"
#include "algorithms/exploration/view_directions.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct VantageParams {
  BubbleParams bubble;
  ViewParams views;
  LocalParams local;
  double min_move_m = 0.5;       // a vantage point nearer than this to x_k is not a new base point
  double settle_s = 0.5;         // at rest this long before looking around
  double goal_margin_m = 0.4;    // a move's goal stops this short of the depth along u
  double no_progress_s = 180.0;  // no new base point for this long: the end (kTimeout)
  size_t max_bases = 400;
  size_t max_views = 16384;
  // Beyond the thesis: an entry still unexplored after this many moves chosen for it is given up.
  uint8_t max_attempts = 3;
  // Beyond the thesis: this many base points in a row that explored nothing of U_k end the
  // mission (section 3.6's "no coverage expected", for the whole place).
  int stall_bases = 12;
  // Beyond the thesis: base points whose local decisions the back-trace search makes per Step
  // (each is a full local decision; a search over every base point in one step overran the
  // task's budget on big floors), the rest on the following steps.
  int search_per_step = 16;
};

// The config keys of VantageParams (algorithms/param_table.h).
inline ParamRows<VantageParams> VantageParamRows() {
  static const ParamRow<VantageParams> kRows[] = {
      {"explore.min_move_m", &VantageParams::min_move_m, 0.05, 20.0, "m",
       "a vantage point nearer than this is not a new base point"},
      {"explore.settle_s", &VantageParams::settle_s, 0.0, 10.0, "s",
       "at rest this long before looking around"},
      {"explore.timeout_s", &VantageParams::no_progress_s, 1.0, 1e6, "s",
       "no new vantage point (or frontier goal) for this long: the end"},
      {"explore.max_nodes", &VantageParams::max_bases, 1, 5000, "",
       "the most nodes an exploration makes"},
  };
  return kRows;
}

enum class ExploreState : uint8_t {
  kSettling = 0,
  kMoving = 1,
  kReturning = 2,
  kFinished = 3,
  kSearching = 4,  // at rest, looking for the nearest base point that has a direction
};
enum class ExploreEnd : uint8_t {
  kNone = 0,
  kCovered = 1,      // U_k is empty
  kNoDirection = 2,  // back at the first base point with no movement direction left
  kTimeout = 3,      // no new base point for no_progress_s
  kCapacity = 4,     // max_bases reached
  kFault = 5,        // set by the task: a sensor fault ended it
  kStalled = 6,      // stall_bases base points in a row explored nothing of U_k
};
const char* ExploreEndName(ExploreEnd e);

struct ExploreInput {
  Pose2d pose;  // place frame
  double v_mps = 0.0;
  double omega_radps = 0.0;
  std::span<const float> xs, ys;  // the merged scan, robot frame
  bool scan_new = false;          // the scan arrived since the last step
  double now_s = 0.0;
  bool nav_ended = false;  // the navigator ended the current goal (arrived or failed)
};

struct ExploreOutput {
  bool publish = false;  // a new goal (has_goal) or a stop
  bool has_goal = false;
  Pose2d goal;
  bool new_base = false;     // this step added base point bases().size() - 1
  int32_t returned_to = -1;  // this step ended a back-trace at this base point
};

class VantageExplorer {
 public:
  explicit VantageExplorer(const VantageParams& params);
  ExploreOutput Step(const ExploreInput& in);

  ExploreState state() const { return state_; }
  ExploreEnd end() const { return end_; }
  const std::vector<Pose2d>& bases() const { return bases_; }
  // The base point each base point was reached from (-1: the first).
  const std::vector<int32_t>& parents() const { return parents_; }
  const std::vector<ViewDirection>& unexplored() const { return unexplored_; }
  size_t explored_count() const { return explored_count_; }
  size_t given_up() const { return given_up_; }
  int32_t current() const { return current_; }
  const LaserBubble& bubble(size_t base) const { return bubbles_[base]; }
  // The seam for place detection (issue 14): true while x(t) is in the place being explored.
  bool SamePlace(const Pose2d&) const { return true; }

 private:
  void AddBase(const Pose2d& pose, std::span<const float> xs, std::span<const float> ys);
  // Local then global decisions at base point current_; fills *out with the goal or the end.
  void Decide(const Pose2d& robot, double now_s, ExploreOutput* out);
  bool IsVantagePoint(const ExploreInput& in);
  // Decides at x_k in the given pass (local_decisions.h) and moves along the best direction;
  // false when there is none.
  bool DecideHere(const Pose2d& robot, double now_s, DecisionPass pass, ExploreOutput* out);
  // Moves along the best of directions_ from x_k; false when there is none (or the base point's
  // memory of taken directions is full).
  bool MoveAlongBest(const Pose2d& robot, ExploreOutput* out);
  // Orders the other base points for the back-trace search: x_{k-1} first, then by distance.
  void StartSearch(const Pose2d& robot, DecisionPass pass);
  // Decides at up to search_per_step more of them; the first with a direction, -1 for none yet
  // (the pass is over once search_next_ reaches the end of order_).
  int32_t SearchStep();
  // The search came back with `found` (-1: none in this pass): back-trace, or the next pass.
  void AfterSearch(int32_t found, const Pose2d& robot, double now_s, ExploreOutput* out);
  void ReturnTo(int32_t base, double now_s, ExploreOutput* out);
  void Finish(ExploreEnd end, ExploreOutput* out);

  VantageParams params_;
  LocalDecider decider_;
  std::vector<Pose2d> bases_;
  std::vector<int32_t> parents_;
  std::vector<LaserBubble> bubbles_;
  std::vector<std::vector<double>> taken_;  // per base point, directions taken from it
  std::vector<uint8_t> failed_returns_;     // per base point, returns that did not get there
  std::vector<ViewDirection> unexplored_;
  std::vector<ViewDirection> fresh_;  // the new base point's directions, before filtering
  std::vector<MoveDirection> directions_;
  // Scratch for the back-trace search: another base point's directions are decided again
  // when the robot is back there, never taken from here.
  std::vector<MoveDirection> elsewhere_directions_;
  std::vector<std::pair<double, int32_t>> order_;  // the back-trace search's
  size_t search_next_ = 0;
  DecisionPass search_pass_ = DecisionPass::kFull;
  LaserBubble current_bubble_;
  LaserBubble moved_bubble_;
  size_t explored_count_ = 0;
  int stalled_bases_ = 0;
  size_t given_up_ = 0;
  ExploreState state_ = ExploreState::kSettling;
  ExploreEnd end_ = ExploreEnd::kNone;
  int32_t current_ = -1;  // the base point the robot is at or moved from
  int32_t target_ = -1;   // kReturning: the base point it goes back to
  double move_bearing_rad_ = 0.0;
  Pose2d move_start_;
  double state_since_s_ = 0.0;
  double last_base_s_ = 0.0;
  bool started_ = false;
};

}  // namespace toponav::algorithms
