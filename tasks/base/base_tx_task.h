// base_tx: sends the governed velocity to the base, last in every frame so that a hazard seen
// by base_rx stops the base in the same frame.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    safe_cmd (VelocityMsg)
//   outputs   hal::Base velocity command
//   missing   no safe_cmd yet, or one older than a frame: sends zero velocity
#pragma once

#include "exec/task.h"
#include "hal/base.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class BaseTxTask final : public exec::Task {
 public:
  explicit BaseTxTask(hal::Base* base) : base_(base) {}
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  hal::Base* base_;
  exec::Reader<VelocityMsg> cmd_in_;
};

}  // namespace toponav::tasks
