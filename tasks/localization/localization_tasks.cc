#include "tasks/localization/localization_tasks.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace toponav::tasks {

using algorithms::Between;
using algorithms::Compose;
using algorithms::Pose2d;
using algorithms::WrapAngle;

namespace {

algorithms::ScanMatchParams TaskMatchParams() {
  algorithms::ScanMatchParams p;
  p.heading_window_rad = 0.6;  // the EKF's prior is trusted to this
  return p;
}

}  // namespace

LaserLocTask::LaserLocTask(const algorithms::ReferenceMap* map, int laser_every)
    : map_(map),
      every_(std::max(1, laser_every)),
      matcher_(TaskMatchParams()),
      xs_(ScanMsg::kMaxPoints),
      ys_(ScanMsg::kMaxPoints) {}

exec::Status LaserLocTask::Wire(exec::ChannelBus& bus) {
  scan_in_ = bus.Subscribe<ScanMsg>(kChannelScan);
  pose_in_ = bus.Subscribe<MapPoseMsg>(kChannelMapPose);
  fix_out_ = bus.Provide<PoseFixMsg>(kChannelLaserFix);
  return exec::Status::Ok();
}

exec::StepStatus LaserLocTask::Step(const exec::StepContext& ctx) {
  if (!scan_in_.has_value() || scan_in_.seq() == last_scan_seq_ || scan_in_.stamp() != ctx.now) {
    return exec::StepStatus::kOk;  // no new scan this frame
  }
  last_scan_seq_ = scan_in_.seq();
  if (scans_++ % static_cast<uint64_t>(every_) != 0) return exec::StepStatus::kOk;
  if (!pose_in_.has_value() || map_ == nullptr || map_->empty()) return exec::StepStatus::kNoInput;
  const MapPoseMsg& prior_msg = pose_in_.value();
  const Pose2d prior{prior_msg.x_m, prior_msg.y_m, prior_msg.yaw_rad};
  const int k = algorithms::NearestNode(*map_, prior.x_m, prior.y_m, 1.0);
  if (k < 0) return exec::StepStatus::kDegraded;
  const algorithms::ReferenceNode& node = (*map_)[static_cast<size_t>(k)];
  const ScanMsg& scan = scan_in_.value();
  const size_t n = std::min<size_t>(scan.count, xs_.size());
  for (size_t i = 0; i < n; ++i) {
    xs_[i] = scan.x_m[i];
    ys_[i] = scan.y_m[i];
  }
  if (!matcher_.SetReference(node.xs, node.ys) ||
      !matcher_.SetCurrent({xs_.data(), n}, {ys_.data(), n})) {
    return exec::StepStatus::kDegraded;
  }
  const algorithms::MatchResult m = matcher_.Match(Between(node.pose, prior));
  if (!m.ok || !m.covariance.allFinite()) return exec::StepStatus::kDegraded;
  const Pose2d fix = Compose(node.pose, m.pose);
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  const double c = std::cos(node.pose.yaw_rad), s = std::sin(node.pose.yaw_rad);
  rot(0, 0) = c;
  rot(0, 1) = -s;
  rot(1, 0) = s;
  rot(1, 1) = c;
  Eigen::Matrix3d r = rot * m.covariance * rot.transpose();
  r(0, 0) += 1e-4;
  r(1, 1) += 1e-4;
  r(2, 2) += 2.5e-5;
  PoseFixMsg msg;
  msg.x_m = fix.x_m;
  msg.y_m = fix.y_m;
  msg.yaw_rad = fix.yaw_rad;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) msg.covariance[static_cast<size_t>(3 * i + j)] = r(i, j);
  msg.node = static_cast<uint32_t>(k);
  msg.quality = static_cast<uint32_t>(m.disks_matched);
  fix_out_.Publish(msg, ctx.now);
  ++fixes_;
  return exec::StepStatus::kOk;
}

CameraLocTask::CameraLocTask(const algorithms::ReferenceMap* map, int camera_every)
    : map_(map),
      every_(std::max(1, camera_every)),
      dfc_(PanoramaMsg::kWidth, PanoramaMsg::kHeight) {
  if (map_ != nullptr) {
    for (const algorithms::ReferenceNode& n : *map_) nodes_.push_back({n.pose, n.descriptor});
  }
}

exec::Status CameraLocTask::Wire(exec::ChannelBus& bus) {
  pano_in_ = bus.Subscribe<PanoramaMsg>(kChannelPanorama);
  fix_out_ = bus.Provide<PoseFixMsg>(kChannelCameraFix);
  return exec::Status::Ok();
}

exec::StepStatus CameraLocTask::Step(const exec::StepContext& ctx) {
  if (!pano_in_.has_value() || pano_in_.seq() == last_seq_ || pano_in_.stamp() != ctx.now) {
    return exec::StepStatus::kOk;
  }
  last_seq_ = pano_in_.seq();
  if (ctx.frame - last_frame_ < every_) return exec::StepStatus::kOk;
  last_frame_ = ctx.frame;
  if (nodes_.empty()) return exec::StepStatus::kNoInput;
  const PanoramaMsg& pano = pano_in_.value();
  if (!dfc_.Compute(pano.gray, PanoramaMsg::kWidth, PanoramaMsg::kHeight, &current_)) {
    return exec::StepStatus::kDegraded;
  }
  const algorithms::InterpolationResult r =
      algorithms::LocalInterpolation(nodes_, algorithms::Describe(current_));
  if (!r.ok || r.best_node < 0) return exec::StepStatus::kDegraded;
  const algorithms::ReferenceNode& k = (*map_)[static_cast<size_t>(r.best_node)];
  PoseFixMsg msg;
  msg.x_m = r.x_m;
  msg.y_m = r.y_m;
  msg.yaw_rad = WrapAngle(k.pose.yaw_rad + algorithms::HeadingDifference(k.dfc, current_));
  // The camera's accuracy in the simulated protocol (docs/benchmarks.md): about 0.1 m, 0.1 rad.
  msg.covariance = {0.15 * 0.15, 0, 0, 0, 0.15 * 0.15, 0, 0, 0, 0.1 * 0.1};
  msg.node = static_cast<uint32_t>(r.best_node);
  msg.quality = static_cast<uint32_t>(r.candidates);
  fix_out_.Publish(msg, ctx.now);
  ++fixes_;
  return exec::StepStatus::kOk;
}

EkfTask::EkfTask(const Pose2d& start, double frame_s) : frame_s_(frame_s) {
  ekf_.Reset(start, Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal());
}

exec::Status EkfTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  laser_in_ = bus.Subscribe<PoseFixMsg>(kChannelLaserFix);
  camera_in_ = bus.Subscribe<PoseFixMsg>(kChannelCameraFix);
  pose_out_ = bus.Provide<MapPoseMsg>(kChannelMapPose);
  return exec::Status::Ok();
}

exec::StepStatus EkfTask::Step(const exec::StepContext& ctx) {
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
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = f.covariance[static_cast<size_t>(3 * i + j)];
    if (ekf_.UpdatePose({f.x_m, f.y_m, f.yaw_rad}, r) == algorithms::EkfInput::kAccepted) {
      last_fused_ = ctx.now;
    }
  };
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
  pose_out_.Publish(msg, ctx.now);
  return msg.degraded ? exec::StepStatus::kDegraded : exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
