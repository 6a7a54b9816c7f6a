#include "tasks/localization/laser_loc_task.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace toponav::tasks {

using algorithms::Between;
using algorithms::Compose;
using algorithms::Pose2d;

namespace {

algorithms::ScanMatchParams TaskMatchParams(double refine_spacing_m) {
  algorithms::ScanMatchParams p;
  p.heading_window_rad = 0.6;  // the EKF's prior is trusted to this
  p.refine_spacing_m = std::max(0.0, refine_spacing_m);
  return p;
}

}  // namespace

LaserLocTask::LaserLocTask(const algorithms::ReferenceMap* map, int laser_every,
                           double degenerate_info, double refine_spacing_m)
    : map_(map),
      every_(std::max(1, laser_every)),
      matcher_(TaskMatchParams(refine_spacing_m)),
      xs_(ScanMsg::kMaxPoints),
      ys_(ScanMsg::kMaxPoints),
      degenerate_info_(std::max(0.0, degenerate_info)) {}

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
  if (prior_msg.restarts != restarts_seen_) {  // a new start: not anchored until matched again
    restarts_seen_ = prior_msg.restarts;
    anchored_ = false;
  }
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
  if (k != reference_node_) {
    reference_node_ = matcher_.SetReference(node.xs, node.ys) ? k : -1;
    if (reference_node_ < 0) return exec::StepStatus::kDegraded;
  }
  if (!matcher_.SetCurrent({xs_.data(), n}, {ys_.data(), n})) return exec::StepStatus::kDegraded;
  matcher_.set_degenerate_info(anchored_ ? degenerate_info_ : 0.0);
  const algorithms::MatchResult m = matcher_.Match(Between(node.pose, prior));
  if (!m.ok || !m.covariance.allFinite()) return exec::StepStatus::kDegraded;
  if (degenerate_info_ > 0.0 && m.min_info >= degenerate_info_) anchored_ = true;
  if (m.degenerate) ++degenerate_fixes_;
  const Pose2d fix = Compose(node.pose, m.pose);
  Eigen::Matrix3d r = algorithms::CovarianceInParentFrame(m.covariance, node.pose.yaw_rad);
  r(0, 0) += 1e-4;
  r(1, 1) += 1e-4;
  r(2, 2) += 2.5e-5;
  PoseFixMsg msg;
  msg.x_m = fix.x_m;
  msg.y_m = fix.y_m;
  msg.yaw_rad = fix.yaw_rad;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(msg.covariance.data()) = r;
  msg.node = static_cast<uint32_t>(k);
  msg.quality = static_cast<uint32_t>(m.disks_matched);
  fix_out_.Publish(msg, ctx.now);
  ++fixes_;
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
