#include "exec/app/session/telemetry.h"

#include <algorithm>
#include <cmath>

#include "exec/app/session/ros_messages.h"

namespace toponav::app {

Telemetry::Telemetry(const exec::ChannelBus& bus, exec::log::Recorder* recorder,
                     const hal::sim::SimEnvironment* sim, algorithms::Pose2d odom_origin,
                     int every_frames, size_t expected_points)
    : odom_(bus.Peek<tasks::OdometryMsg>(tasks::kChannelOdom)),
      safe_cmd_(bus.Peek<tasks::VelocityMsg>(tasks::kChannelSafeCmd)),
      scan_(bus.Peek<tasks::ScanMsg>(tasks::kChannelScan)),
      map_pose_(bus.Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose)),
      route_(bus.Peek<tasks::RouteMsg>(tasks::kChannelRoute)),
      recorder_(recorder),
      sim_(sim),
      origin_(odom_origin),
      every_frames_(std::max(1, every_frames)) {
  track_.reserve(expected_points);
  laser_points_.reserve(std::min<size_t>(expected_points * 140, 600'000));
  buffer_.reserve(1024);
}

algorithms::Pose2d Telemetry::ToWorld(double x, double y, double yaw) const {
  const double c = std::cos(origin_.yaw_rad), s = std::sin(origin_.yaw_rad);
  return {origin_.x_m + c * x - s * y, origin_.y_m + s * x + c * y, origin_.yaw_rad + yaw};
}

void Telemetry::OnFrameEnd(int64_t frame, exec::Duration now,
                           const std::vector<uint64_t>& /*hashes*/) {
  if (safe_cmd_.has_value() && safe_cmd_.value().stop_reason != 0) ++stop_frames_;
  if (frame % every_frames_ != 0 || !odom_.has_value()) return;
  const tasks::OdometryMsg& o = odom_.value();
  const algorithms::Pose2d ow = ToWorld(o.x_m, o.y_m, o.yaw_rad);
  TrackPoint p;
  p.t_s = exec::ToSeconds(now);
  p.odom_x_m = ow.x_m;
  p.odom_y_m = ow.y_m;
  if (sim_ != nullptr) {
    p.truth_x_m = sim_->pose().x_m;
    p.truth_y_m = sim_->pose().y_m;
  }
  p.stop_reason = safe_cmd_.has_value() ? safe_cmd_.value().stop_reason : 0;
  track_.push_back(p);

  // Once a second, the latest merged scan in the world frame (ground truth pose in simulation).
  if (scan_.has_value() && scan_.seq() != last_scan_seq_ && frame % (10 * every_frames_) == 0 &&
      laser_points_.size() + tasks::ScanMsg::kMaxPoints < laser_points_.capacity()) {
    last_scan_seq_ = scan_.seq();
    const algorithms::Pose2d base =
        sim_ != nullptr
            ? algorithms::Pose2d{sim_->pose().x_m, sim_->pose().y_m, sim_->pose().yaw_rad}
            : ow;
    const double c = std::cos(base.yaw_rad), s = std::sin(base.yaw_rad);
    const tasks::ScanMsg& scan = scan_.value();
    for (uint32_t i = 0; i < scan.count; ++i) {
      laser_points_.emplace_back(static_cast<float>(base.x_m + c * scan.x_m[i] - s * scan.y_m[i]),
                                 static_cast<float>(base.y_m + s * scan.x_m[i] + c * scan.y_m[i]));
    }
  }
  if (recorder_ == nullptr) return;
  PlanarState st{recorder_->BagTimeNs(now), o.x_m, o.y_m, o.yaw_rad, o.v_mps, o.omega_radps};
  SerializeOdometry(st, &buffer_);
  recorder_->WriteTelemetry("/odom", OdometryType(), now, buffer_);
  SerializeTf(st, &buffer_);
  recorder_->WriteTelemetry("/tf", TfType(), now, buffer_);
  if (safe_cmd_.has_value()) {
    SerializeTwist(safe_cmd_.value().v_mps, safe_cmd_.value().omega_radps, &buffer_);
    recorder_->WriteTelemetry("/cmd_vel", TwistType(), now, buffer_);
  }
  if (scan_.has_value() && scan_.seq() != written_scan_seq_) {
    written_scan_seq_ = scan_.seq();
    const tasks::ScanMsg& scan = scan_.value();
    SerializeLaserScan(st.time_ns, scan.x_m.data(), scan.y_m.data(), scan.count, kScanBins,
                       range_min_m_, range_max_m_, &buffer_);
    recorder_->WriteTelemetry("/scan", LaserScanType(), now, buffer_);
  }
  if (map_pose_.has_value() && map_pose_.seq() != written_map_pose_seq_) {
    written_map_pose_seq_ = map_pose_.seq();
    const tasks::MapPoseMsg& m = map_pose_.value();
    PlanarState pose{st.time_ns, m.x_m, m.y_m, m.yaw_rad, 0.0, 0.0};
    SerializeMapPose(pose, m.var_x, m.var_y, m.var_yaw, &buffer_);
    recorder_->WriteTelemetry("/toponav/map_pose", PoseWithCovarianceType(), now, buffer_);
    // map -> odom = map_pose * odom^-1, so that map -> odom -> base_link is the map pose.
    const algorithms::Pose2d map_odom = algorithms::Compose(
        {m.x_m, m.y_m, m.yaw_rad}, algorithms::Between({o.x_m, o.y_m, o.yaw_rad}, {}));
    PlanarState tf{st.time_ns, map_odom.x_m, map_odom.y_m, map_odom.yaw_rad, 0.0, 0.0};
    SerializeTfMapOdom(tf, &buffer_);
    recorder_->WriteTelemetry("/tf", TfType(), now, buffer_);
  }
  if (route_.has_value() && route_.value().id != written_route_id_) {
    const tasks::RouteMsg& r = route_.value();
    written_route_id_ = r.id;
    const uint32_t n = std::min<uint32_t>(r.count, tasks::RouteMsg::kMaxGoals);
    SerializePath(st.time_ns, map_pose_.has_value() ? "map" : "odom", r.x_m.data(), r.y_m.data(),
                  r.yaw_rad.data(), n, &buffer_);
    recorder_->WriteTelemetry("/toponav/route", PathType(), now, buffer_);
  }
}

}  // namespace toponav::app
