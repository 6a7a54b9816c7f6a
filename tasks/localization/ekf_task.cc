#include "tasks/localization/ekf_task.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "algorithms/localization/global_start.h"

namespace toponav::tasks {

using algorithms::Between;
using algorithms::Pose2d;
// The messages' row-major 3 x 3 covariances.
using RowMajor3d = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

EkfTask::EkfTask(const Pose2d& start, double frame_s, bool camera_fix,
                 const algorithms::PoseEkfParams& params)
    : ekf_(params), frame_s_(frame_s), camera_fix_(camera_fix) {
  ekf_.Reset(start, Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal());
}

exec::Status EkfTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  laser_in_ = bus.Subscribe<PoseFixMsg>(kChannelLaserFix);
  if (camera_fix_) camera_in_ = bus.Subscribe<PoseFixMsg>(kChannelCameraFix);
  if (operator_poses_) operator_in_ = bus.Subscribe<OperatorMsg>(kChannelOperator);
  if (await_global_) global_in_ = bus.Subscribe<GlobalStartMsg>(kChannelGlobalStart);
  pose_out_ = bus.Provide<MapPoseMsg>(kChannelMapPose);
  return exec::Status::Ok();
}

exec::StepStatus EkfTask::Step(const exec::StepContext& ctx) {
  if (operator_poses_ && operator_in_.has_value() && operator_in_.value().poses != operator_seen_) {
    const OperatorMsg& op = operator_in_.value();
    operator_seen_ = op.poses;
    const Eigen::Vector3d var(std::max(op.pose_var_x, kMinResetVariance),
                              std::max(op.pose_var_y, kMinResetVariance),
                              std::max(op.pose_var_yaw, kMinResetVariance));
    ekf_.Reset({op.pose_x_m, op.pose_y_m, op.pose_yaw_rad}, var.asDiagonal());
    ++restarts_;
    last_fused_ = ctx.now;  // not degraded: the operator said where it is
    started_ = true;
  }
  if (!started_ && global_in_.has_value() &&
      global_in_.value().state == static_cast<uint8_t>(algorithms::GlobalStartState::kLocated)) {
    const GlobalStartMsg& g = global_in_.value();
    Eigen::Matrix3d r = RowMajor3d(g.covariance.data());
    for (int i = 0; i < 3; ++i) r(i, i) = std::max(r(i, i), kMinResetVariance);
    ekf_.Reset({g.x_m, g.y_m, g.yaw_rad}, r);
    ++restarts_;
    last_fused_ = ctx.now;
    started_ = true;
  }
  if (odom_in_.has_value()) {
    const OdometryMsg& o = odom_in_.value();
    if (have_odom_) {
      // The odometry increment since the last frame, as speed and yaw rate over the frame.
      const Pose2d d =
          Between({last_odom_.x_m, last_odom_.y_m, last_odom_.yaw_rad}, {o.x_m, o.y_m, o.yaw_rad});
      const double ds = std::copysign(std::hypot(d.x_m, d.y_m), d.x_m);
      ekf_.Predict(ds / frame_s_, d.yaw_rad / frame_s_, frame_s_);
    }
    last_odom_ = o;
    have_odom_ = true;
  }
  const auto fuse = [&](const exec::Reader<PoseFixMsg>& in, uint64_t* seq) {
    if (!in.has_value() || in.seq() == *seq) return;
    *seq = in.seq();
    const PoseFixMsg& f = in.value();
    const Eigen::Matrix3d r = RowMajor3d(f.covariance.data());
    if (ekf_.UpdatePose({f.x_m, f.y_m, f.yaw_rad}, r) == algorithms::EkfInput::kAccepted) {
      last_fused_ = ctx.now;
    }
  };
  if (!started_) {
    // Not localized yet: the fixes so far are taken as seen, nothing is published.
    if (laser_in_.has_value()) laser_seq_ = laser_in_.seq();
    if (camera_in_.has_value()) camera_seq_ = camera_in_.seq();
    return exec::StepStatus::kNoInput;
  }
  fuse(laser_in_, &laser_seq_);
  fuse(camera_in_, &camera_seq_);
  MapPoseMsg msg;
  const Pose2d p = ekf_.pose();
  msg.x_m = p.x_m;
  msg.y_m = p.y_m;
  msg.yaw_rad = p.yaw_rad;
  msg.var_x = ekf_.covariance()(0, 0);
  msg.var_y = ekf_.covariance()(1, 1);
  msg.var_yaw = ekf_.covariance()(2, 2);
  msg.fused = ekf_.fused();
  msg.gated = ekf_.gated();
  msg.invalid = ekf_.invalid();
  msg.degraded = exec::ToSeconds(ctx.now - last_fused_) > 5.0;
  msg.restarts = restarts_ + ekf_.reacquisitions();
  pose_out_.Publish(msg, ctx.now);
  return msg.degraded ? exec::StepStatus::kDegraded : exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
