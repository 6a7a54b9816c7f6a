#include "tasks/nav/nav_task.h"

#include <algorithm>
#include <cmath>

namespace toponav::tasks {

using algorithms::NavCommand;
using algorithms::NavState;
using algorithms::Pose2d;

const char* GoalOutcomeName(GoalOutcome o) {
  switch (o) {
    case GoalOutcome::kPending:
      return "pending";
    case GoalOutcome::kArrived:
      return "arrived";
    case GoalOutcome::kNoProgress:
      return "no progress";
    case GoalOutcome::kBlocked:
      return "blocked";
  }
  return "?";
}

NavTask::NavTask(const NavTaskParams& params)
    : params_(params), results_(params.goals.size()), guide_(GuideMsg::kMaxPoints) {
  if (params_.route_input) {
    // Room for any route, so that taking one does not allocate.
    params_.goals.clear();
    params_.goals.reserve(RouteMsg::kMaxGoals);
    results_.clear();
    results_.reserve(RouteMsg::kMaxGoals);
  }
  controller_ =
      MakeGoalController(params_.controller, params_.reactive, params_.astar_dwa, params_.origin);
  status_.goals_total = static_cast<uint32_t>(params_.goals.size());
}

exec::Status NavTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  if (params_.use_map_pose) map_pose_in_ = bus.Subscribe<MapPoseMsg>(kChannelMapPose);
  if (params_.route_input) route_in_ = bus.Subscribe<RouteMsg>(kChannelRoute);
  scan_in_ = bus.Subscribe<ScanMsg>(kChannelScan);
  if (params_.guide) guide_in_ = bus.Subscribe<GuideMsg>(kChannelGuide);
  cmd_out_ = bus.Provide<VelocityMsg>(kChannelCmdVel);
  status_out_ = bus.Provide<NavStatusMsg>(kChannelNav);
  return exec::Status::Ok();
}

void NavTask::StartGoal(size_t index, exec::Duration now) {
  status_.goal_index = static_cast<uint32_t>(index);
  if (index >= params_.goals.size()) {
    status_.done = true;
    return;
  }
  Pose2d g = params_.goals[index];
  status_.goal_x_m = g.x_m;
  status_.goal_y_m = g.y_m;
  // A goal of any heading (NaN): approached straight from here, arrived on position alone.
  const bool any_heading = std::isnan(g.yaw_rad);
  if (any_heading) {
    const Pose2d robot = RobotPose();
    g.yaw_rad = std::atan2(g.y_m - robot.y_m, g.x_m - robot.x_m);
  }
  controller_->SetGoal(g, any_heading);  // drops the guide
  guide_.Clear();
  best_route_m_ = 1e300;
  straight_progress_at_ = now;
  best_dist_m_ = 1e300;
  progress_at_ = now;
  blocked_since_ = exec::Duration(-1);
}

void NavTask::EndGoal(GoalOutcome outcome, exec::Duration now) {
  GoalResult& r = results_[status_.goal_index];
  r.outcome = outcome;
  r.end_s = exec::ToSeconds(now);
  status_.last_arrived = outcome == GoalOutcome::kArrived;
  if (outcome == GoalOutcome::kArrived) {
    ++status_.arrived;
  } else {
    ++status_.failed;
  }
  StartGoal(status_.goal_index + 1, now);
}

Pose2d NavTask::RobotPose() const {
  return NavFramePose(odom_in_, map_pose_in_, params_.use_map_pose);
}

void NavTask::FeedScan(const Pose2d& robot, int64_t now_ns) {
  if (scan_in_.seq() == last_scan_seq_) return;
  last_scan_seq_ = scan_in_.seq();
  controller_->OnScan(robot, scan_in_.value(), now_ns);
}

void NavTask::TakeGuide(const Pose2d& robot) {
  if (!guide_in_.has_value() || guide_in_.value().route_id == guide_route_id_) return;
  const GuideMsg& m = guide_in_.value();
  guide_route_id_ = m.route_id;
  if (status_.done || m.goal_index != status_.goal_index) return;
  const size_t n = std::min<size_t>(m.count, GuideMsg::kMaxPoints);
  const Pose2d& goal = params_.goals[status_.goal_index];
  const bool leads_to_goal =
      n > 0 && std::abs(m.x_m[n - 1] - goal.x_m) < 1e-3 && std::abs(m.y_m[n - 1] - goal.y_m) < 1e-3;
  const size_t len = leads_to_goal ? n : 0;  // a route for an earlier goal sequence is not this one
  guide_.Assign(len, [&m](size_t i) { return Pose2d{m.x_m[i], m.y_m[i], m.yaw_rad[i]}; });
  controller_->SetGuide(guide_.view());
  if (guide_.empty()) return;
  // A new route: progress is measured along it. A route over a metre longer than the best so far
  // (a detour found) restarts the measure; a route's arrival never counts as progress itself.
  const double remaining = guide_.Remaining(robot.x_m, robot.y_m);
  if (remaining > best_route_m_ + 1.0) best_route_m_ = remaining;
}

bool NavTask::TakeRoute() {
  if (!route_in_.has_value() || route_in_.value().count == 0) return false;
  const RouteMsg& r = route_in_.value();
  if (r.id == route_id_) return true;
  route_id_ = r.id;
  const size_t n = std::min<size_t>(r.count, RouteMsg::kMaxGoals);
  params_.goals.resize(n);  // reserved at construction: no allocation
  for (size_t i = 0; i < n; ++i) params_.goals[i] = {r.x_m[i], r.y_m[i], r.yaw_rad[i]};
  results_.assign(n, GoalResult{});
  status_ = NavStatusMsg{};
  status_.goals_total = static_cast<uint32_t>(n);
  started_ = false;
  return true;
}

VelocityMsg NavTask::DriveGoal(const Pose2d& robot, const OdometryMsg& odom, exec::Duration now) {
  const int64_t now_ns = now.count();
  const NavCommand c = controller_->Step(robot, odom, now_ns);
  VelocityMsg cmd;
  cmd.v_mps = c.v_mps;
  cmd.omega_radps = c.omega_radps;
  status_.state = static_cast<uint8_t>(c.state);
  const Pose2d& g = params_.goals[status_.goal_index];
  const double dist = std::hypot(g.x_m - robot.x_m, g.y_m - robot.y_m);
  if (dist < best_dist_m_ - params_.progress_m || c.state == NavState::kAligning) {
    best_dist_m_ = std::min(best_dist_m_, dist);
    progress_at_ = now;
    straight_progress_at_ = now;
  }
  if (!guide_.empty() && exec::ToSeconds(now - straight_progress_at_) <
                             kGuidedProgressFactor * params_.progress_timeout_s) {
    const double remaining = guide_.Remaining(robot.x_m, robot.y_m);
    if (remaining < best_route_m_ - params_.progress_m) {
      best_route_m_ = remaining;
      progress_at_ = now;
    }
  }
  if (c.state == NavState::kBlocked) {
    if (blocked_since_.count() < 0) blocked_since_ = now;
  } else {
    blocked_since_ = exec::Duration(-1);
  }
  // The goal ends: arrived, no progress for progress_timeout_s, or blocked for
  // blocked_timeout_s. The robot stops in this release either way.
  if (c.state == NavState::kArrived) {
    EndGoal(GoalOutcome::kArrived, now);
    return VelocityMsg{};
  }
  if (exec::ToSeconds(now - progress_at_) > params_.progress_timeout_s) {
    EndGoal(GoalOutcome::kNoProgress, now);
    return VelocityMsg{};
  }
  if (blocked_since_.count() >= 0 &&
      exec::ToSeconds(now - blocked_since_) > params_.blocked_timeout_s) {
    EndGoal(GoalOutcome::kBlocked, now);
    return VelocityMsg{};
  }
  return cmd;
}

void NavTask::UpdateStatusFromController() {
  if (status_.done) status_.state = static_cast<uint8_t>(NavState::kIdle);
  controller_->FillStatus(&status_);
}

exec::StepStatus NavTask::Step(const exec::StepContext& ctx) {
  controller_->TakePlan();
  const bool inputs = odom_in_.has_value() && scan_in_.has_value() &&
                      (!params_.use_map_pose || map_pose_in_.has_value());
  if (!inputs) {
    cmd_out_.Publish(VelocityMsg{}, ctx.now);
    status_out_.Publish(status_, ctx.now);
    return exec::StepStatus::kNoInput;
  }
  const Pose2d robot = RobotPose();
  FeedScan(robot, ctx.now.count());
  if (params_.route_input && !TakeRoute()) {
    cmd_out_.Publish(VelocityMsg{}, ctx.now);
    status_out_.Publish(status_, ctx.now);
    return exec::StepStatus::kNoInput;  // waiting for a route
  }
  if (!started_) {
    started_ = true;
    StartGoal(0, ctx.now);
  }
  if (params_.guide && !status_.done) TakeGuide(robot);
  const VelocityMsg cmd =
      status_.done ? VelocityMsg{} : DriveGoal(robot, odom_in_.value(), ctx.now);
  controller_->HandOverPlan();
  UpdateStatusFromController();
  cmd_out_.Publish(cmd, ctx.now);
  status_out_.Publish(status_, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
