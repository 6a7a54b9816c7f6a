#include "tasks/nav/guide_task.h"

#include <algorithm>

namespace toponav::tasks {

using algorithms::Pose2d;
using algorithms::RouteSearch;

GuideTask::GuideTask(const GuideTaskParams& params)
    : params_(params), grid_(params.grid, params.origin.x_m, params.origin.y_m) {}

exec::Status GuideTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  if (params_.use_map_pose) map_pose_in_ = bus.Subscribe<MapPoseMsg>(kChannelMapPose);
  scan_in_ = bus.Subscribe<ScanMsg>(kChannelScan);
  nav_in_ = bus.Subscribe<NavStatusMsg>(kChannelNav);
  guide_out_ = bus.Provide<GuideMsg>(kChannelGuide);
  return exec::Status::Ok();
}

Pose2d GuideTask::RobotPose() const {
  return NavFramePose(odom_in_, map_pose_in_, params_.use_map_pose);
}

void GuideTask::Publish(exec::Duration now) {
  msg_.search = static_cast<uint8_t>(grid_.state());
  guide_out_.Publish(msg_, now);
}

exec::StepStatus GuideTask::Step(const exec::StepContext& ctx) {
  const bool inputs = odom_in_.has_value() && scan_in_.has_value() && nav_in_.has_value() &&
                      (!params_.use_map_pose || map_pose_in_.has_value());
  if (!inputs) return exec::StepStatus::kNoInput;
  const Pose2d robot = RobotPose();
  if (scan_in_.seq() != last_scan_seq_) {
    last_scan_seq_ = scan_in_.seq();
    const ScanMsg& scan = scan_in_.value();
    grid_.AddScan(robot, {scan.x_m.data(), scan.count}, {scan.y_m.data(), scan.count});
  }
  const NavStatusMsg& nav = nav_in_.value();
  if (nav.done || nav.goal_index >= nav.goals_total) {
    searching_goal_ = false;
    msg_.count = 0;
    msg_.goal_index = nav.goal_index;
    Publish(ctx.now);
    return exec::StepStatus::kOk;
  }
  const float gx = static_cast<float>(nav.goal_x_m), gy = static_cast<float>(nav.goal_y_m);
  const bool new_goal =
      !searching_goal_ || nav.goal_index != goal_index_ || gx != goal_x_m_ || gy != goal_y_m_;
  if (new_goal) {
    // A new goal: the old route leads elsewhere.
    msg_.count = 0;
    msg_.goal_index = nav.goal_index;
    ++msg_.route_id;
  }
  const bool due = grid_.state() != RouteSearch::kSearching &&
                   exec::ToSeconds(ctx.now - search_started_) >= params_.replan_s;
  if (new_goal || due) {
    grid_.Search(robot, {nav.goal_x_m, nav.goal_y_m, 0.0});
    searching_goal_ = true;
    goal_index_ = nav.goal_index;
    goal_x_m_ = gx;
    goal_y_m_ = gy;
    search_started_ = ctx.now;
  }
  const RouteSearch before = grid_.state();
  if (grid_.Step() == RouteSearch::kFound && before == RouteSearch::kSearching) {
    const auto route = grid_.route();
    const size_t n = std::min(route.size(), GuideMsg::kMaxPoints);
    for (size_t i = 0; i < n; ++i) {
      msg_.x_m[i] = static_cast<float>(route[i].x_m);
      msg_.y_m[i] = static_cast<float>(route[i].y_m);
      msg_.yaw_rad[i] = static_cast<float>(route[i].yaw_rad);
    }
    // Beyond kMaxPoints the route is cut; its last point is then the goal itself.
    if (n < route.size()) {
      msg_.x_m[n - 1] = static_cast<float>(route.back().x_m);
      msg_.y_m[n - 1] = static_cast<float>(route.back().y_m);
    }
    msg_.count = static_cast<uint32_t>(n);
    ++msg_.route_id;
  } else if (grid_.state() == RouteSearch::kUnreachable && before == RouteSearch::kSearching) {
    msg_.count = 0;  // no route on what is known: nav drives without one
    ++msg_.route_id;
  }
  Publish(ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
