// ekf: the pose EKF of thesis section 4.4 (algorithms/localization/pose_ekf.h). Predicts with
// the odometry increment since the last release and fuses each new fix.
//   inputs   odom (OdometryMsg), laser_fix, camera_fix (PoseFixMsg); with operator poses,
//            operator (OperatorMsg): each new initial pose (RViz's 2D Pose Estimate) resets the
//            filter to it with its variances (at least kMinResetVariance)
//            with a global start, global_start (GlobalStartMsg): the filter starts at the pose
//            it finds; until then nothing is published (so nothing drives)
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
  static constexpr double kMinResetVariance = 1e-4;
  // Read the operator channel's initial poses (call before Wire).
  void TakeOperatorPoses() { operator_poses_ = true; }
  // Start where global_loc says instead of at `start` (call before Wire). An operator's initial
  // pose starts it too.
  void AwaitGlobalStart() {
    started_ = false;
    await_global_ = true;
  }
  bool started() const { return started_; }
  exec::Status Wire(exec::ChannelBus& bus) override;
  uint64_t resets() const { return operator_seen_; }
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  algorithms::PoseEkf ekf_;
  double frame_s_;
  bool camera_fix_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Reader<PoseFixMsg> laser_in_;
  exec::Reader<PoseFixMsg> camera_in_;
  exec::Reader<OperatorMsg> operator_in_;
  exec::Reader<GlobalStartMsg> global_in_;
  bool await_global_ = false;
  bool started_ = true;
  bool operator_poses_ = false;
  uint64_t operator_seen_ = 0;
  uint64_t restarts_ = 0;  // operator poses and global starts taken (MapPoseMsg::restarts)
  exec::Writer<MapPoseMsg> pose_out_;
  OdometryMsg last_odom_;
  bool have_odom_ = false;
  uint64_t laser_seq_ = 0, camera_seq_ = 0;
  exec::Duration last_fused_{0};
};

}  // namespace toponav::tasks
