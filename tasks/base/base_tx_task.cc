#include "tasks/base/base_tx_task.h"

namespace toponav::tasks {

exec::Status BaseTxTask::Wire(exec::ChannelBus& bus) {
  cmd_in_ = bus.Subscribe<VelocityMsg>(kChannelSafeCmd);
  return exec::Status::Ok();
}

exec::StepStatus BaseTxTask::Step(const exec::StepContext& ctx) {
  const bool fresh = cmd_in_.IsFresh(ctx.now, exec::Duration(0));
  const double v = fresh ? cmd_in_.value().v_mps : 0.0;
  const double w = fresh ? cmd_in_.value().omega_radps : 0.0;
  if (!base_->SendVelocity(v, w)) return exec::StepStatus::kFault;
  return fresh ? exec::StepStatus::kOk : exec::StepStatus::kNoInput;
}

}  // namespace toponav::tasks
