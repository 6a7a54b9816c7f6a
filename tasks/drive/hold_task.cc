#include "tasks/drive/hold_task.h"

namespace toponav::tasks {

exec::Status HoldTask::Wire(exec::ChannelBus& bus) {
  if (teleop_) operator_in_ = bus.Subscribe<OperatorMsg>(kChannelOperator);
  cmd_out_ = bus.Provide<VelocityMsg>(kChannelCmdVel);
  return exec::Status::Ok();
}

exec::StepStatus HoldTask::Step(const exec::StepContext& ctx) {
  VelocityMsg cmd;
  if (teleop_ && operator_in_.has_value()) {
    const OperatorMsg& op = operator_in_.value();
    if (op.velocities > 0 &&
        exec::ToSeconds(ctx.now - exec::Duration(op.velocity_at_ns)) <= timeout_s_) {
      cmd.v_mps = op.cmd_v_mps;
      cmd.omega_radps = op.cmd_omega_radps;
    }
  }
  cmd_out_.Publish(cmd, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
