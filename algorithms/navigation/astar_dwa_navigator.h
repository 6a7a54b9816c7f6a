// The thesis's baseline (section 2.5, appendix A): a global path by A* on the laser occupancy
// grid with the target-orientation heuristic, followed by the Dynamic Window Approach.
//
// A* (8-connected, no corner cutting): a cell is free when its distance to the nearest occupied
// cell is at least the robot radius; a step costs its length times 1 + cost_scale * (1 - d /
// inflation_m) within inflation_m of obstacles. Heuristic, eq. A.1:
//   h(c) = |c_g - c| + tau_b / |c_g - c| * (1 - [cos alpha_g, sin alpha_g] . u(c_g - c))
// (|c_g - c| floored at one cell). Replanned every replan_s and when the path becomes blocked.
//
// DWA (table 2.2): vx_samples x vth_samples constant (v, omega) pairs in the dynamic window
// [v -+ a dt] x [omega -+ alpha dt] with v >= 0 (the thesis limits DWA to positive speeds),
// each rolled out for sim_time; a rollout whose footprint reaches an obstacle is discarded;
// the rest score
//   path_bias * (distance of its end to the path) + goal_bias * (distance of its end to the local
//   goal, the path point lookahead_m ahead) + occdist_scale * (max obstacle cost along it),
// the smallest wins. Arrival and the final turn to the goal heading are the shared ArrivalParams.
// With a guide (SetGuide: a route over what the lasers have mapped, route_grid.h, as Nav2's global
// planner gives its controller) and the goal outside the costmap window, A* plans to the route
// point guide_horizon_m along it instead of the goal (picked up at the next replan), and the
// costmap window follows the robot (recentred when the robot comes within
// recentre_margin_m of its edge): the baseline's A* then stays bounded on building-sized maps.
// Beyond the thesis, the safety governor's rule (velocity_governor.h): it holds forward speed
// while an obstacle lies within governor_stop_m (plus the braking distance) ahead of the robot's
// round front, in a band governor_margin_m wider than the robot on each side. DWA's round
// footprint passes such places (a door jamb 0.2 m beside the robot), and DWA would keep asking
// for a speed the governor keeps at 0. So DWA applies the governor's test to the last scan (the
// points the governor tests, those within kNearScan_m): held where the robot is, it samples no
// forward speed, and its turns in place score a turn after which the region is free first, then
// the least heading error to the local goal. Off by default (respect_governor,
// nav.dwa_respects_governor): measured in docs/benchmarks/navigation.md, it gains goals on the
// building tours and loses some in the thesis's dense scenarios. A* itself is costmap_astar.h. With
// defer_plan, Step does not plan: when a plan is due it leaves a PlanRequest (start, target) for
// the drive task, which plans on a copy of the costmap on its worker and hands the path back with
// AdoptPlan; DWA follows the path it has meanwhile. Buffers are sized at construction; Step and
// OnScan do not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/navigation/costmap_astar.h"
#include "algorithms/navigation/local_costmap.h"
#include "algorithms/navigation/nav_types.h"
#include "algorithms/navigation/route_points.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct AstarDwaParams {
  double v_max_mps = 0.4;
  double omega_max_radps = 1.0;
  double accel_mps2 = 0.5;
  double yaw_accel_radps2 = 3.5;
  double control_dt_s = 0.04;
  double robot_radius_m = 0.177;
  double inflation_m = 0.5;
  double cost_scale = 3.0;
  double tau_b = 0.5;  // eq. A.1 bias
  double replan_s = 0.5;
  int vx_samples = 10;
  int vth_samples = 20;
  double sim_time_s = 3.0;
  double sim_dt_s = 0.1;
  double path_bias = 72.0;
  double goal_bias = 24.0;
  double occdist_scale = 0.01;
  double lookahead_m = 1.0;
  bool respect_governor = false;
  bool defer_plan = true;         // the drive task plans on its worker (TakePlanRequest, AdoptPlan)
  double governor_stop_m = 0.08;  // safety.stop_distance_m
  double governor_margin_m = 0.03;  // kFrontLateralMargin_m
  double guide_horizon_m = 8.0;
  double recentre_margin_m = 4.0;
  size_t max_guide_points = 512;
  CostmapParams costmap;
  ArrivalParams arrival;
};

// The config keys of AstarDwaParams (algorithms/param_table.h).
inline ParamRows<AstarDwaParams> AstarDwaParamRows() {
  static const ParamRow<AstarDwaParams> kRows[] = {
      {"nav.path_bias", &AstarDwaParams::path_bias, 0.0, 1000.0, "",
       "DWA's weight on the distance to the path (table 2.2)"},
      {"nav.goal_bias", &AstarDwaParams::goal_bias, 0.0, 1000.0, "",
       "DWA's weight on the distance to the goal"},
      {"nav.vx_samples", &AstarDwaParams::vx_samples, 1, 100, "", "DWA's forward speed samples"},
      {"nav.vth_samples", &AstarDwaParams::vth_samples, 1, 100, "", "DWA's turn rate samples"},
      {"nav.sim_time_s", &AstarDwaParams::sim_time_s, 0.1, 10.0, "s", "DWA's forward simulation"},
      {"nav.tau_b", &AstarDwaParams::tau_b, 0.0, 100.0, "", "A*'s cost bias (eq. A.1)"},
      {"nav.dwa_respects_governor", &AstarDwaParams::respect_governor, 0, 0, "",
       "DWA samples no forward speed the safety governor would hold, and turns in place (off: as "
       "the thesis ran it)"},
      {"nav.astar_on_worker", &AstarDwaParams::defer_plan, 0, 0, "",
       "A* on a worker: the drive row declares DWA's budget, not the flood's (off: as the thesis "
       "ran it, which does not fit its frame beside localization)"},
  };
  return kRows;
}

class AstarDwaNavigator {
 public:
  // The costmap window is centred on `origin` (odom frame), normally the start pose.
  AstarDwaNavigator(const AstarDwaParams& params, const Pose2d& origin);

  // Drops the guide; `any_heading`: arrival on position alone (nav_types.h).
  void SetGoal(const Pose2d& goal, bool any_heading = false);
  // A route to the goal (start to goal, same frame); empty: none.
  void SetGuide(std::span<const Pose2d> route);
  void OnScan(const Pose2d& robot, std::span<const float> xs, std::span<const float> ys,
              int64_t now_ns);
  // `v_now`, `omega_now`: the robot's current speeds (for the dynamic window).
  NavCommand Step(const Pose2d& robot, double v_now_mps, double omega_now_radps, int64_t now_ns);

  // The current global path (odom frame), for pictures and tests.
  std::span<const Pose2d> path() const { return {path_.data(), path_len_}; }
  const LocalCostmap& costmap() const { return costmap_; }
  // Plans from `start` to the goal; false when no path exists.
  bool Plan(const Pose2d& start);
  // With defer_plan: the plan Step asked for since the last call (then in flight until
  // AdoptPlan), and its result. A result for a goal since replaced is dropped.
  struct PlanRequest {
    Pose2d start, target;
    uint32_t goal_id = 0;
  };
  bool TakePlanRequest(PlanRequest* out);
  void AdoptPlan(const PlanRequest& request, bool found, std::span<const Pose2d> path);
  AstarCost Cost() const;

 private:
  bool PathBlocked() const;
  // What A* plans to: the goal, or with a guide the route point guide_horizon_m ahead.
  Pose2d PlanTarget(const Pose2d& robot) const;
  // The path point nearest the robot and the local goal lookahead_m further along the path.
  void LocalGoal(const Pose2d& robot, size_t* nearest, size_t* local) const;
  // The DWA cost of driving (v, w) for sim_time_s from `robot`: path and local-goal distance
  // and occupancy (Base Local Planner's weights); +inf when the rollout collides.
  double RolloutCost(const Pose2d& robot, double v, double w, size_t nearest, size_t local) const;
  bool Free(int cx, int cy) const;
  // Whether the governor would hold forward speed moving at v_mps with the robot turned by
  // dyaw_rad from where the last scan was taken (its FrontClearance and HoldClearance).
  bool GovernorHolds(double dyaw_rad, double v_mps);
  void Adopt(std::span<const Pose2d> path);

  AstarDwaParams params_;
  LocalCostmap costmap_;
  Pose2d goal_;
  bool has_goal_ = false;
  RoutePoints guide_;
  ArrivalTracker arrival_;
  int64_t last_plan_ns_ = 0;
  bool planned_ = false;
  CostmapAstar astar_;  // sized for the costmap unless defer_plan
  std::vector<Pose2d> path_;
  uint32_t goal_id_ = 0;
  PlanRequest request_;
  bool request_pending_ = false, in_flight_ = false, plan_failed_ = false;
  bool replan_now_ = false;  // the window moved: plan again at once
  static constexpr size_t kMaxScanPoints = 4096;
  static constexpr double kNearScan_m = 0.8;  // beyond any region the governor tests
  // The last scan's points within kNearScan_m (base_link), kMaxScanPoints at most.
  std::vector<float> scan_x_, scan_y_;
  std::vector<float> turned_x_, turned_y_;  // GovernorHolds' scratch, as many
  size_t scan_n_ = 0;
  size_t path_len_ = 0;
};

}  // namespace toponav::algorithms
