// ekf: the pose EKF of thesis section 4.4 (algorithms/localization/pose_ekf.h). Predicts with
// the odometry increment since the last release and fuses each new fix.
//   inputs   odom (OdometryMsg), laser_fix, camera_fix (PoseFixMsg)
//   outputs  map_pose (MapPoseMsg; degraded after 5 s without a fused fix)
// Rate and budget: the task table (exec/app/stack/task_table.cc). Step allocates nothing.
#pragma once

#include <cstdint>

#include "algorithms/localization/pose_ekf.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class EkfTask final : public exec::Task {
 public:
  // `camera_fix`: fuse the camera's fixes too (only when a camera_loc task writes them).
  EkfTask(const algorithms::Pose2d& start, double frame_s, bool camera_fix = true,
          const algorithms::PoseEkfParams& params = {});
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  algorithms::PoseEkf ekf_;
  double frame_s_;
  bool camera_fix_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Reader<PoseFixMsg> laser_in_;
  exec::Reader<PoseFixMsg> camera_in_;
  exec::Writer<MapPoseMsg> pose_out_;
  OdometryMsg last_odom_;
  bool have_odom_ = false;
  uint64_t laser_seq_ = 0, camera_seq_ = 0;
  exec::Duration last_fused_{0};
};

}  // namespace toponav::tasks
