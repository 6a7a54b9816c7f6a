// drive (nav.controller: scripted, or goals without lasers): the scripted drive.
// With waypoints (in the odom frame) it visits them in order: turn in place towards the next one
// when it is more than 0.5 rad off, otherwise drive with omega = 1.5 * heading error and
// v = min(speed, distance); a waypoint within 0.15 m is reached. Without waypoints it drives a
// square with rounded corners: straight for straight_s, then turn until the heading has advanced
// by pi/2. The safety task, not this one, keeps the robot off obstacles.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    odom (OdometryMsg)
//   outputs   cmd_vel (VelocityMsg)
//   missing   no odometry yet: publishes zero velocity
#pragma once

#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

struct ScriptedDriveParams {
  double speed_mps = 0.3;
  double yaw_rate_radps = 0.8;
  double straight_s = 4.0;
  std::vector<algorithms::Pose2d> waypoints;  // odom frame
};

// The config keys of ScriptedDriveParams (algorithms/param_table.h).
inline algorithms::ParamRows<ScriptedDriveParams> ScriptedDriveParamRows() {
  static const algorithms::ParamRow<ScriptedDriveParams> kRows[] = {
      {"drive.speed_mps", &ScriptedDriveParams::speed_mps, 0.0, 2.0, "m/s",
       "the scripted drive's speed on the straights"},
      {"drive.yaw_rate_radps", &ScriptedDriveParams::yaw_rate_radps, 0.0, 10.0, "rad/s",
       "its turn rate at the corners"},
      {"drive.straight_s", &ScriptedDriveParams::straight_s, 0.1, 3600.0, "s",
       "the length of a straight"},
  };
  return kRows;
}

class ScriptedDriveTask final : public exec::Task {
 public:
  explicit ScriptedDriveTask(const ScriptedDriveParams& params) : params_(params) {}
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  enum class Phase { kStraight, kTurn };
  VelocityMsg Square(const exec::StepContext& ctx, double yaw);
  VelocityMsg FollowWaypoints(const OdometryMsg& odom);
  size_t next_waypoint_ = 0;

 public:
  size_t waypoints_reached() const { return next_waypoint_; }

 private:
  ScriptedDriveParams params_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Writer<VelocityMsg> cmd_out_;
  Phase phase_ = Phase::kStraight;
  exec::Duration phase_start_{0};
  double turn_start_yaw_rad_ = 0.0;
};

}  // namespace toponav::tasks
