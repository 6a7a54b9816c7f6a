#include "tasks/drive/hold_task.h"

namespace toponav::tasks {

exec::Status HoldTask::Wire(exec::ChannelBus& bus) {
  cmd_out_ = bus.Provide<VelocityMsg>(kChannelCmdVel);
  return exec::Status::Ok();
}

exec::StepStatus HoldTask::Step(const exec::StepContext& ctx) {
  cmd_out_.Publish(VelocityMsg{}, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
