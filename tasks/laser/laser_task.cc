#include "tasks/laser/laser_task.h"

#include "algorithms/perception/scan_merge.h"

namespace toponav::tasks {

exec::Status LaserTask::Wire(exec::ChannelBus& bus) {
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  scan_out_ = bus.Provide<ScanMsg>(kChannelScan);
  return exec::Status::Ok();
}

void LaserTask::Append(const Latest& l, exec::Duration now) {
  const algorithms::Pose2d mount{l.scan.mount_x_m, l.scan.mount_y_m, l.scan.mount_yaw_rad};
  algorithms::ScanGeometry g;
  g.angle_min_rad = l.scan.angle_min_rad;
  g.angle_increment_rad = l.scan.angle_increment_rad;
  g.time_increment_s = l.scan.time_increment_s;
  g.range_min_m = l.scan.range_min_m;
  g.range_max_m = l.scan.range_max_m;
  algorithms::Motion m;
  if (odom_in_.has_value()) {
    m.v_mps = odom_in_.value().v_mps;
    m.omega_radps = odom_in_.value().omega_radps;
  }
  msg_.count = static_cast<uint32_t>(algorithms::AppendScanPoints(
      {l.scan.ranges_m.data(), static_cast<size_t>(l.scan.count)}, g, mount, m,
      exec::ToSeconds(now - l.received), msg_.x_m, msg_.y_m, msg_.count));
}

exec::StepStatus LaserTask::Step(const exec::StepContext& ctx) {
  bool front_new = false;
  if (front_->Poll(&incoming_)) {
    front_latest_.scan = incoming_;
    front_latest_.received = ctx.now;
    ++front_latest_.count;
    front_new = true;
  }
  if (rear_->Poll(&incoming_)) {
    rear_latest_.scan = incoming_;
    rear_latest_.received = ctx.now;
    ++rear_latest_.count;
  }
  const exec::Duration stale = exec::Duration(static_cast<int64_t>(params_.stale_after_s * 1e9));
  const bool front_fresh = front_latest_.count > 0 && ctx.now - front_latest_.received <= stale;
  const bool rear_fresh = rear_latest_.count > 0 && ctx.now - rear_latest_.received <= stale;
  // Publish on each front scan; if the front laser is gone, on each rear scan instead.
  const bool rear_leads = !front_fresh && rear_fresh && rear_latest_.received == ctx.now;
  if (!front_new && !rear_leads) {
    return front_fresh || rear_fresh ? exec::StepStatus::kOk : exec::StepStatus::kNoInput;
  }
  msg_.count = 0;
  msg_.front_fresh = front_fresh;
  msg_.rear_fresh = rear_fresh;
  msg_.front_scans = front_latest_.count;
  msg_.rear_scans = rear_latest_.count;
  if (front_fresh) Append(front_latest_, ctx.now);
  msg_.front_count = msg_.count;
  if (rear_fresh) Append(rear_latest_, ctx.now);
  scan_out_.Publish(msg_, ctx.now);
  return front_fresh && rear_fresh ? exec::StepStatus::kOk : exec::StepStatus::kDegraded;
}

}  // namespace toponav::tasks
