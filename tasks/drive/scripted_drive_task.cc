#include "tasks/drive/scripted_drive_task.h"

#include <cmath>

#include "algorithms/geometry/pose2d.h"

namespace toponav::tasks {

exec::Status ScriptedDriveTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  cmd_out_ = bus.Provide<VelocityMsg>(kChannelCmdVel);
  return exec::Status::Ok();
}

exec::StepStatus ScriptedDriveTask::Step(const exec::StepContext& ctx) {
  VelocityMsg cmd;
  if (!odom_in_.has_value()) {
    cmd_out_.Publish(cmd, ctx.now);
    return exec::StepStatus::kNoInput;
  }
  const double yaw = odom_in_.value().yaw_rad;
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
  cmd_out_.Publish(cmd, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
