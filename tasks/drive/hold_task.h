// drive (no mission): holds the base still. With no goals, no route and no exploration, and
// nav.controller not set to `scripted`, nothing has asked the robot to move, so this task
// publishes a zero velocity every step; the safety task and base_tx stay active (hazards,
// stale devices and faults are still reported), but the base never gets a non-zero speed.
//
// With teleoperation asked for (ros.accept_cmd_vel: the operator's /cmd_vel), it passes on the
// operator's last velocity while it is younger than the timeout, and zero otherwise (a dead-man):
// the safety task still limits and stops it.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    with teleoperation, operator (OperatorMsg)
//   outputs   cmd_vel (VelocityMsg: zero, or the operator's velocity)
//   missing   no operator velocity, or an old one: zero
#pragma once

#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class HoldTask final : public exec::Task {
 public:
  // Pass on the operator's velocities younger than `timeout_s` (call before Wire).
  void TakeOperatorVelocity(double timeout_s) {
    teleop_ = true;
    timeout_s_ = timeout_s;
  }
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  exec::Writer<VelocityMsg> cmd_out_;
  exec::Reader<OperatorMsg> operator_in_;
  bool teleop_ = false;
  double timeout_s_ = 0.5;
};

}  // namespace toponav::tasks
