#include "tasks/drive/scripted_drive_task.h"

#include <algorithm>
#include <cmath>

#include "algorithms/geometry/pose2d.h"

namespace toponav::tasks {

exec::Status ScriptedDriveTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  cmd_out_ = bus.Provide<VelocityMsg>(kChannelCmdVel);
  return exec::Status::Ok();
}

VelocityMsg ScriptedDriveTask::FollowWaypoints(const OdometryMsg& odom) {
  VelocityMsg cmd;
  while (next_waypoint_ < params_.waypoints.size()) {
    const algorithms::Pose2d& w = params_.waypoints[next_waypoint_];
    const double dx = w.x_m - odom.x_m, dy = w.y_m - odom.y_m;
    const double dist = std::hypot(dx, dy);
    if (dist < 0.15) {
      ++next_waypoint_;
      continue;
    }
    const double err = algorithms::WrapAngle(std::atan2(dy, dx) - odom.yaw_rad);
    cmd.omega_radps = std::clamp(1.5 * err, -params_.yaw_rate_radps, params_.yaw_rate_radps);
    cmd.v_mps = std::abs(err) > 0.5 ? 0.0 : std::min(params_.speed_mps, dist);
    break;
  }
  return cmd;
}

VelocityMsg ScriptedDriveTask::Square(const exec::StepContext& ctx, double yaw) {
  VelocityMsg cmd;
  if (phase_ == Phase::kStraight) {
    if (exec::ToSeconds(ctx.now - phase_start_) >= params_.straight_s) {
      phase_ = Phase::kTurn;
      turn_start_yaw_rad_ = yaw;
    }
  } else if (std::abs(algorithms::WrapAngle(yaw - turn_start_yaw_rad_)) >= M_PI / 2.0) {
    phase_ = Phase::kStraight;
    phase_start_ = ctx.now;
  }
  if (phase_ == Phase::kStraight) {
    cmd.v_mps = params_.speed_mps;
  } else {
    cmd.v_mps = 0.2 * params_.speed_mps;
    cmd.omega_radps = params_.yaw_rate_radps;
  }
  return cmd;
}

exec::StepStatus ScriptedDriveTask::Step(const exec::StepContext& ctx) {
  if (!odom_in_.has_value()) {
    cmd_out_.Publish(VelocityMsg{}, ctx.now);
    return exec::StepStatus::kNoInput;
  }
  const OdometryMsg& odom = odom_in_.value();
  const VelocityMsg cmd =
      params_.waypoints.empty() ? Square(ctx, odom.yaw_rad) : FollowWaypoints(odom);
  cmd_out_.Publish(cmd, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
