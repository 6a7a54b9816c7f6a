// safety: the velocity governor (algorithms/safety/velocity_governor.h) between the controller
// and the base.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    cmd_vel (VelocityMsg), base_state (BaseStateMsg), scan (ScanMsg)
//   outputs   safe_cmd (VelocityMsg with the stop reason)
//   missing   no cmd_vel for safety.cmd_timeout_s: ramp to zero; no base_state for
//             safety.base_timeout_s: zero at once; a hazard bit: zero at once; no scan for
//             safety.laser_timeout_s: zero at once; an obstacle within safety.stop_distance_m
//             ahead: no forward speed
#pragma once

#include "algorithms/safety/velocity_governor.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class SafetyTask final : public exec::Task {
 public:
  SafetyTask(const algorithms::GovernorLimits& limits, double frame_s, double robot_radius_m)
      : limits_(limits), frame_s_(frame_s), robot_radius_m_(robot_radius_m) {}
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  algorithms::GovernorLimits limits_;
  double frame_s_;
  double robot_radius_m_;
  exec::Reader<VelocityMsg> cmd_in_;
  exec::Reader<ScanMsg> scan_in_;
  exec::Reader<BaseStateMsg> base_in_;
  exec::Writer<VelocityMsg> safe_out_;
  algorithms::GovernorOutput previous_;
};

}  // namespace toponav::tasks
