// drive: the scripted drive of the main job until the navigation issue brings the controller.
// It drives a square with rounded corners, closed on odometry: straight for drive.straight_s,
// then turn at drive.yaw_rate_radps until the heading has advanced by pi/2.
//
//   rate      10 Hz, normal
//   inputs    odom (OdometryMsg)
//   outputs   cmd_vel (VelocityMsg)
//   missing   no odometry yet: publishes zero velocity
#pragma once

#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

struct ScriptedDriveParams {
  double speed_mps = 0.3;
  double yaw_rate_radps = 0.8;
  double straight_s = 4.0;
};

class ScriptedDriveTask final : public exec::Task {
 public:
  explicit ScriptedDriveTask(const ScriptedDriveParams& params) : params_(params) {}
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  enum class Phase { kStraight, kTurn };
  ScriptedDriveParams params_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Writer<VelocityMsg> cmd_out_;
  Phase phase_ = Phase::kStraight;
  exec::Duration phase_start_{0};
  double turn_start_yaw_rad_ = 0.0;
};

}  // namespace toponav::tasks
