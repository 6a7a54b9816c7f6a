// base_rx: reads the base and integrates odometry.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    hal::Base (feedback frames)
//   outputs   base_state (BaseStateMsg), odom (OdometryMsg), both stamped with the frame time
//   missing   no frame this release: nothing is published (so the stamps age and the safety task
//             stops the robot after safety.base_timeout_s) and Step returns kNoInput
#pragma once

#include "algorithms/odometry/wheel_odometry.h"
#include "exec/task.h"
#include "hal/base.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class BaseRxTask final : public exec::Task {
 public:
  BaseRxTask(hal::Base* base, const algorithms::WheelOdometryParams& params)
      : base_(base), odometry_(params) {}

  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  hal::Base* base_;
  algorithms::WheelOdometry odometry_;
  exec::Writer<BaseStateMsg> state_out_;
  exec::Writer<OdometryMsg> odom_out_;
  hal::BaseFeedback feedback_;
  bool have_time_ = false;
  uint16_t last_device_ms_ = 0;
};

}  // namespace toponav::tasks
