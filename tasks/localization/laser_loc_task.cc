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

// A scan with fewer returns is no keyframe (a blinded laser, an open hall): a poor reference.
constexpr size_t kMinKeyframePoints = 100;

}  // namespace

LaserLocTask::LaserLocTask(const algorithms::ReferenceMap* map, int laser_every,
                           double degenerate_info, double refine_spacing_m,
                           const LaserKeyframeParams& keyframes)
    : map_(map),
      kf_(keyframes),
      every_(std::max(1, laser_every)),
      matcher_(TaskMatchParams(refine_spacing_m)),
      xs_(ScanMsg::kMaxPoints),
      ys_(ScanMsg::kMaxPoints),
      degenerate_info_(std::max(0.0, degenerate_info)) {
  if (kf_.enabled) {
    own_.resize(static_cast<size_t>(std::max(1, kf_.capacity)));
    for (algorithms::ReferenceNode& n : own_) {
      n.xs.reserve(ScanMsg::kMaxPoints);
      n.ys.reserve(ScanMsg::kMaxPoints);
    }
    anchored_ = true;  // the map is the robot's own: its frame is where the EKF started
  }
}

std::span<const algorithms::ReferenceNode> LaserLocTask::Nodes() const {
  if (kf_.enabled) return keyframe_map();
  if (map_ == nullptr) return {};
  return {map_->data(), map_->size()};
}

bool LaserLocTask::AddKeyframe(const Pose2d& pose, size_t n) {
  if (keyframes_ >= own_.size()) {
    ++keyframes_refused_;
    return false;
  }
  algorithms::ReferenceNode& node = own_[keyframes_];
  node.pose = pose;
  node.xs.assign(xs_.begin(), xs_.begin() + static_cast<std::ptrdiff_t>(n));  // within capacity
  node.ys.assign(ys_.begin(), ys_.begin() + static_cast<std::ptrdiff_t>(n));
  ++keyframes_;
  return true;
}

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
  if (!pose_in_.has_value() || (!kf_.enabled && (map_ == nullptr || map_->empty()))) {
    return exec::StepStatus::kNoInput;
  }
  const MapPoseMsg& prior_msg = pose_in_.value();
  if (prior_msg.restarts != restarts_seen_) {  // a new start: not anchored until matched again
    restarts_seen_ = prior_msg.restarts;
    anchored_ = kf_.enabled;
  }
  const Pose2d prior{prior_msg.x_m, prior_msg.y_m, prior_msg.yaw_rad};
  const ScanMsg& scan = scan_in_.value();
  const size_t n = std::min<size_t>(scan.count, xs_.size());
  for (size_t i = 0; i < n; ++i) {
    xs_[i] = scan.x_m[i];
    ys_[i] = scan.y_m[i];
  }
  const std::span<const algorithms::ReferenceNode> nodes = Nodes();
  // A node is matched within 1 m, or with sparser keyframes a quarter beyond their spacing.
  const double reach_m = kf_.enabled ? std::max(1.0, 1.25 * kf_.spacing_m) : 1.0;
  const int k = algorithms::NearestNode(nodes, prior.x_m, prior.y_m, reach_m);
  if (k < 0) {
    if (!kf_.enabled || n < kMinKeyframePoints) return exec::StepStatus::kDegraded;
    // The first node, or lost beyond every node's reach: a node at the EKF's own pose.
    const bool first = keyframes_ == 0;
    if (!AddKeyframe(prior, n)) return exec::StepStatus::kDegraded;
    if (!first) ++keyframes_unmatched_;
    return exec::StepStatus::kOk;
  }
  const algorithms::ReferenceNode& node = nodes[static_cast<size_t>(k)];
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
  if (kf_.enabled && n >= kMinKeyframePoints &&
      std::hypot(m.pose.x_m, m.pose.y_m) >= kf_.spacing_m) {
    (void)AddKeyframe(fix, n);  // the next scans match against it
  }
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
