// drive (no mission): holds the base still. With no goals, no route and no exploration, and
// nav.controller not set to `scripted`, nothing has asked the robot to move, so this task
// publishes a zero velocity every step; the safety task and base_tx stay active (hazards,
// stale devices and faults are still reported), but the base never gets a non-zero speed.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    none
//   outputs   cmd_vel (VelocityMsg, always zero)
//   missing   nothing to miss
#pragma once

#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class HoldTask final : public exec::Task {
 public:
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  exec::Writer<VelocityMsg> cmd_out_;
};

}  // namespace toponav::tasks
