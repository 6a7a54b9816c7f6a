#include "algorithms/navigation/astar_dwa_navigator.h"

#include "algorithms/safety/velocity_governor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {

AstarDwaNavigator::AstarDwaNavigator(const AstarDwaParams& params, const Pose2d& origin)
    : params_(params),
      costmap_(params.costmap, origin.x_m, origin.y_m),
      guide_(params.max_guide_points),
      astar_(params.defer_plan ? 0 : static_cast<size_t>(costmap_.size()) * costmap_.size()) {
  path_.resize(static_cast<size_t>(costmap_.size()) * costmap_.size());
  scan_x_.resize(kMaxScanPoints);
  scan_y_.resize(kMaxScanPoints);
  turned_x_.resize(kMaxScanPoints);
  turned_y_.resize(kMaxScanPoints);
}

void AstarDwaNavigator::SetGoal(const Pose2d& goal, bool any_heading) {
  goal_ = goal;
  has_goal_ = true;
  arrival_.Reset(any_heading);
  planned_ = false;
  path_len_ = 0;
  guide_.Clear();
  ++goal_id_;  // a plan asked for the goal before is not this goal's
  request_pending_ = false;
  replan_now_ = false;
  plan_failed_ = false;
}

void AstarDwaNavigator::SetGuide(std::span<const Pose2d> route) { guide_.Set(route); }

Pose2d AstarDwaNavigator::PlanTarget(const Pose2d& robot) const {
  size_t k = guide_.Nearest(robot.x_m, robot.y_m);
  // Along the route while inside the horizon and a metre inside the window.
  const double half = 0.5 * costmap_.size() * costmap_.resolution_m() - 1.0;
  const auto inside = [&](const Pose2d& p) {
    return std::abs(p.x_m - costmap_.CentreX()) < half &&
           std::abs(p.y_m - costmap_.CentreY()) < half;
  };
  // A goal in the window is the baseline's own to plan to (thesis section 2.5).
  if (guide_.size() == 0 || inside(goal_)) return goal_;
  double along = 0.0;
  while (k + 1 < guide_.size() && inside(guide_[k + 1])) {
    along += std::hypot(guide_[k + 1].x_m - guide_[k].x_m, guide_[k + 1].y_m - guide_[k].y_m);
    if (along > params_.guide_horizon_m) break;
    ++k;
  }
  return k + 1 == guide_.size() ? goal_ : guide_[k];
}

void AstarDwaNavigator::OnScan(const Pose2d& robot, std::span<const float> xs,
                               std::span<const float> ys, int64_t now_ns) {
  (void)now_ns;
  const double edge = 0.5 * costmap_.size() * costmap_.resolution_m() - params_.recentre_margin_m;
  if (std::abs(robot.x_m - costmap_.CentreX()) > edge ||
      std::abs(robot.y_m - costmap_.CentreY()) > edge) {
    costmap_.Recentre(robot.x_m, robot.y_m);
    replan_now_ = true;  // the path (odom frame) still holds until the new one comes
  }
  costmap_.AddScan(robot, xs, ys);
  scan_n_ = 0;
  for (size_t i = 0; i < std::min(xs.size(), ys.size()) && scan_n_ < kMaxScanPoints; ++i) {
    if (xs[i] * xs[i] + ys[i] * ys[i] > kNearScan_m * kNearScan_m) continue;
    scan_x_[scan_n_] = xs[i];
    scan_y_[scan_n_] = ys[i];
    ++scan_n_;
  }
}

bool AstarDwaNavigator::Free(int cx, int cy) const {
  return costmap_.InBounds(cx, cy) && costmap_.Distance(cx, cy) >= params_.robot_radius_m;
}

bool AstarDwaNavigator::GovernorHolds(double dyaw_rad, double v_mps) {
  // The scan's points in the frame of the robot turned by dyaw_rad, then the governor's own test.
  const double c = std::cos(dyaw_rad), s = std::sin(dyaw_rad);
  for (size_t i = 0; i < scan_n_; ++i) {
    turned_x_[i] = static_cast<float>(c * scan_x_[i] + s * scan_y_[i]);
    turned_y_[i] = static_cast<float>(-s * scan_x_[i] + c * scan_y_[i]);
  }
  const double clearance_m = FrontClearance(turned_x_.data(), turned_y_.data(), scan_n_,
                                            params_.robot_radius_m, params_.governor_margin_m);
  return clearance_m < HoldClearance(params_.governor_stop_m, v_mps, params_.accel_mps2);
}

AstarCost AstarDwaNavigator::Cost() const {
  return {params_.robot_radius_m, params_.inflation_m, params_.cost_scale, params_.tau_b};
}

bool AstarDwaNavigator::Plan(const Pose2d& start) {
  if (!astar_.Plan(costmap_, start, PlanTarget(start), Cost())) {
    path_len_ = 0;
    return false;
  }
  Adopt(astar_.path());
  return true;
}

void AstarDwaNavigator::Adopt(std::span<const Pose2d> path) {
  path_len_ = std::min(path.size(), path_.size());
  std::copy_n(path.begin(), path_len_, path_.begin());
}

bool AstarDwaNavigator::TakePlanRequest(PlanRequest* out) {
  if (!request_pending_) return false;
  *out = request_;
  request_pending_ = false;
  in_flight_ = true;
  return true;
}

void AstarDwaNavigator::AdoptPlan(const PlanRequest& request, bool found,
                                  std::span<const Pose2d> path) {
  in_flight_ = false;
  if (request.goal_id != goal_id_ || !has_goal_) return;  // planned for a goal since replaced
  planned_ = found;
  plan_failed_ = !found;
  if (found) {
    Adopt(path);
  } else {
    path_len_ = 0;
  }
}

bool AstarDwaNavigator::PathBlocked() const {
  for (size_t k = 0; k + 1 < path_len_; ++k) {
    if (!Free(costmap_.CellX(path_[k].x_m), costmap_.CellY(path_[k].y_m)) && k > 2) return true;
  }
  return false;
}

void AstarDwaNavigator::LocalGoal(const Pose2d& robot, size_t* nearest, size_t* local) const {
  // The path point nearest the robot, and the local goal lookahead_m further along.
  *nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < path_len_; ++k) {
    const double d = std::hypot(path_[k].x_m - robot.x_m, path_[k].y_m - robot.y_m);
    if (d < best) best = d, *nearest = k;
  }
  *local = *nearest;
  double along = 0.0;
  while (*local + 1 < path_len_ && along < params_.lookahead_m) {
    along += std::hypot(path_[*local + 1].x_m - path_[*local].x_m,
                        path_[*local + 1].y_m - path_[*local].y_m);
    ++*local;
  }
}

double AstarDwaNavigator::RolloutCost(const Pose2d& robot, double v, double w, size_t nearest,
                                      size_t local) const {
  const int steps =
      std::max(1, static_cast<int>(std::lround(params_.sim_time_s / params_.sim_dt_s)));
  double x = robot.x_m, y = robot.y_m, a = robot.yaw_rad;
  double occ = 0.0;
  for (int s = 0; s < steps; ++s) {
    x += v * std::cos(a) * params_.sim_dt_s;
    y += v * std::sin(a) * params_.sim_dt_s;
    a += w * params_.sim_dt_s;
    const double d = costmap_.DistanceAt(x, y);
    if (d < params_.robot_radius_m) return std::numeric_limits<double>::infinity();
    occ = std::max(occ,
                   254.0 * std::max(0.0, 1.0 - (d - params_.robot_radius_m) / params_.inflation_m));
  }
  const size_t window_end = std::min(path_len_, local + 1);
  double path_dist = std::numeric_limits<double>::infinity();
  for (size_t k = nearest; k < window_end; ++k) {
    path_dist = std::min(path_dist, std::hypot(path_[k].x_m - x, path_[k].y_m - y));
  }
  const double goal_dist = std::hypot(path_[local].x_m - x, path_[local].y_m - y);
  return params_.path_bias * path_dist + params_.goal_bias * goal_dist +
         params_.occdist_scale * occ;
}

NavCommand AstarDwaNavigator::Step(const Pose2d& robot, double v_now_mps, double omega_now_radps,
                                   int64_t now_ns) {
  NavCommand cmd;
  if (!has_goal_) return cmd;
  if (arrival_.Step(robot, goal_, params_.arrival, params_.omega_max_radps, &cmd)) return cmd;
  if (!planned_ || replan_now_ ||
      now_ns - last_plan_ns_ >= static_cast<int64_t>(params_.replan_s * 1e9) || PathBlocked()) {
    if (!params_.defer_plan) {
      planned_ = Plan(robot);
      last_plan_ns_ = now_ns;
      replan_now_ = false;
    } else if (!request_pending_ && !in_flight_) {
      // Asked of the drive task's worker; the path there is followed meanwhile.
      request_ = {robot, PlanTarget(robot), goal_id_};
      request_pending_ = true;
      last_plan_ns_ = now_ns;
      replan_now_ = false;
    }
  }
  if (!planned_ || path_len_ == 0) {
    // Deferred, standing still while a goal's first plan is made is no blockage.
    const bool awaiting = params_.defer_plan && !plan_failed_ && (request_pending_ || in_flight_);
    cmd.state = awaiting ? NavState::kDriving : NavState::kBlocked;
    return cmd;
  }
  size_t nearest = 0, local = 0;
  LocalGoal(robot, &nearest, &local);
  // The dynamic window, sampled vx_samples x vth_samples; the cheapest rollout that does not
  // collide wins.
  const double dt = params_.control_dt_s;
  double v_lo = std::max(0.0, v_now_mps - params_.accel_mps2 * dt);
  double v_hi = std::min(params_.v_max_mps, v_now_mps + params_.accel_mps2 * dt);
  // Held by the governor: turns in place only.
  const bool held = params_.respect_governor && GovernorHolds(0.0, v_now_mps);
  // Held, the turns are ranked by their heading error to the local goal.
  const double to_goal_rad =
      held ? std::atan2(path_[local].y_m - robot.y_m, path_[local].x_m - robot.x_m) : 0.0;
  if (held) v_lo = v_hi = 0.0;
  const double w_lo =
      std::max(-params_.omega_max_radps, omega_now_radps - params_.yaw_accel_radps2 * dt);
  const double w_hi =
      std::min(params_.omega_max_radps, omega_now_radps + params_.yaw_accel_radps2 * dt);
  double best_cost = std::numeric_limits<double>::infinity();
  for (int iv = 0; iv < params_.vx_samples; ++iv) {
    const double v =
        params_.vx_samples > 1 ? v_lo + (v_hi - v_lo) * iv / (params_.vx_samples - 1) : v_hi;
    for (int iw = 0; iw < params_.vth_samples; ++iw) {
      const double w =
          params_.vth_samples > 1 ? w_lo + (w_hi - w_lo) * iw / (params_.vth_samples - 1) : 0.0;
      double cost = RolloutCost(robot, v, w, nearest, local);
      if (held && std::isfinite(cost)) {
        // The same place for every turn: rank by the heading it ends at.
        const double yaw = WrapAngle(robot.yaw_rad + w * params_.sim_time_s);
        cost += (GovernorHolds(w * params_.sim_time_s, 0.0) ? 100.0 : 0.0) +
                std::abs(WrapAngle(to_goal_rad - yaw));
      }
      if (cost < best_cost) {
        best_cost = cost;
        cmd.v_mps = v;
        cmd.omega_radps = w;
      }
    }
  }
  if (!std::isfinite(best_cost)) {
    // Every rollout collides: turn in place towards the local goal (move_base's rotate
    // recovery) and replan next cycle.
    const double bearing = std::atan2(path_[local].y_m - robot.y_m, path_[local].x_m - robot.x_m);
    cmd.v_mps = 0.0;
    cmd.omega_radps =
        std::copysign(0.5 * params_.omega_max_radps, WrapAngle(bearing - robot.yaw_rad));
    cmd.state = NavState::kBlocked;
    planned_ = false;
    return cmd;
  }
  cmd.state = NavState::kDriving;
  return cmd;
}

}  // namespace toponav::algorithms
