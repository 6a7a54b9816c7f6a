#include "exec/app/session/telemetry.h"

#include <algorithm>
#include <cmath>

#include "exec/app/ros/bridge_messages.h"
#include "exec/app/session/ros_messages.h"
#include "hal/urg/scip_protocol.h"

namespace toponav::app {

Telemetry::Telemetry(const exec::ChannelBus& bus, exec::log::Recorder* recorder,
                     const hal::sim::SimEnvironment* sim, algorithms::Pose2d odom_origin,
                     int every_frames, size_t expected_points)
    : odom_(bus.Peek<tasks::OdometryMsg>(tasks::kChannelOdom)),
      safe_cmd_(bus.Peek<tasks::VelocityMsg>(tasks::kChannelSafeCmd)),
      scan_(bus.Peek<tasks::ScanMsg>(tasks::kChannelScan)),
      map_pose_(bus.Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose)),
      route_(bus.Peek<tasks::RouteMsg>(tasks::kChannelRoute)),
      health_(bus.Peek<tasks::HealthMsg>(tasks::kChannelHealth)),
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

// The run picture's track point, and once a second the latest merged scan in the world frame
// (ground truth pose in simulation).
void Telemetry::RecordTrack(int64_t frame, exec::Duration now, const tasks::OdometryMsg& o) {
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
}

void Telemetry::OnFrameEnd(int64_t frame, exec::Duration now,
                           const std::vector<uint64_t>& /*hashes*/) {
  if (safe_cmd_.has_value() && safe_cmd_.value().stop_reason != 0) ++stop_frames_;
  if (frame % every_frames_ != 0 || !odom_.has_value()) return;
  const tasks::OdometryMsg& o = odom_.value();
  RecordTrack(frame, now, o);
  if (recorder_ == nullptr && bridge_ == nullptr) return;
  using bridge::Topic;
  PlanarState st{BagTimeNs(now), o.x_m, o.y_m, o.yaw_rad, o.v_mps, o.omega_radps};
  if (clock_) {
    bridge::SerializeClock(st.time_ns, &buffer_);
    bridge_->Send(Topic::kClock, st.time_ns, buffer_);
  }
  SerializeOdometry(st, &buffer_);
  Emit("/odom", Topic::kOdom, OdometryType(), now, st.time_ns);
  SerializeTf(st, &buffer_);
  Emit("/tf", Topic::kTf, TfType(), now, st.time_ns);
  if (exploring_ && !map_pose_.has_value()) {
    SerializeTfMapOdom({st.time_ns, 0.0, 0.0, 0.0, 0.0, 0.0}, &buffer_);
    Emit("/tf", Topic::kTf, TfType(), now, st.time_ns);
  }
  if (safe_cmd_.has_value()) {
    SerializeTwist(safe_cmd_.value().v_mps, safe_cmd_.value().omega_radps, &buffer_);
    Emit("/cmd_vel", Topic::kCmdVel, TwistType(), now, st.time_ns);
  }
  if (scan_.has_value() && scan_.seq() != written_scan_seq_) {
    written_scan_seq_ = scan_.seq();
    const tasks::ScanMsg& scan = scan_.value();
    SerializeLaserScan(st.time_ns, scan.x_m.data(), scan.y_m.data(), scan.count, kScanBins,
                       range_min_m_, range_max_m_, &buffer_);
    Emit("/scan", Topic::kScan, LaserScanType(), now, st.time_ns);
    EmitLaserScans(now, st.time_ns, scan);
  }
  if (map_pose_.has_value() && map_pose_.seq() != written_map_pose_seq_) {
    written_map_pose_seq_ = map_pose_.seq();
    const tasks::MapPoseMsg& m = map_pose_.value();
    PlanarState pose{st.time_ns, m.x_m, m.y_m, m.yaw_rad, 0.0, 0.0};
    SerializeMapPose(pose, m.var_x, m.var_y, m.var_yaw, &buffer_);
    Emit("/toponav/map_pose", Topic::kMapPose, PoseWithCovarianceType(), now, st.time_ns);
    // map -> odom = map_pose * odom^-1, so that map -> odom -> base_link is the map pose.
    const algorithms::Pose2d map_odom = algorithms::Compose(
        {m.x_m, m.y_m, m.yaw_rad}, algorithms::Between({o.x_m, o.y_m, o.yaw_rad}, {}));
    PlanarState tf{st.time_ns, map_odom.x_m, map_odom.y_m, map_odom.yaw_rad, 0.0, 0.0};
    SerializeTfMapOdom(tf, &buffer_);
    Emit("/tf", Topic::kTf, TfType(), now, st.time_ns);
  }
  if (route_.has_value() && route_.value().id != written_route_id_) {
    const tasks::RouteMsg& r = route_.value();
    written_route_id_ = r.id;
    const uint32_t n = std::min<uint32_t>(r.count, tasks::RouteMsg::kMaxGoals);
    SerializePath(st.time_ns, map_pose_.has_value() ? "map" : "odom", r.x_m.data(), r.y_m.data(),
                  r.yaw_rad.data(), n, &buffer_);
    Emit("/toponav/route", Topic::kRoute, PathType(), now, st.time_ns);
  }
  if (bridge_ != nullptr && frame % (10 * every_frames_) == 0) SendHealth(st.time_ns);
}

void Telemetry::Emit(const char* topic, bridge::Topic bridge_topic,
                     const exec::log::RosMessageType& type, exec::Duration now, int64_t stamp_ns) {
  if (recorder_ != nullptr) recorder_->WriteTelemetry(topic, type, now, buffer_);
  if (bridge_ != nullptr) bridge_->Send(bridge_topic, stamp_ns, buffer_);
}

void Telemetry::SetBridge(bridge::RosBridge* bridge, const Config& config,
                          const exec::Executive* executive, bool clock) {
  bridge_ = bridge;
  executive_ = executive;
  clock_ = clock && bridge != nullptr;
  SetMounts(config);
  last_overruns_.assign(executive->table().size(), 0);
}

void Telemetry::SetMounts(const Config& config) {
  const RobotConfig& r = config.robot;
  front_mount_ = {r.laser_front_x_m, r.laser_front_y_m, r.laser_front_yaw_rad};
  rear_mount_ = {r.laser_rear_x_m, r.laser_rear_y_m, r.laser_rear_yaw_rad};
  laser_xs_.reserve(tasks::ScanMsg::kMaxPoints);
  laser_ys_.reserve(tasks::ScanMsg::kMaxPoints);
}

void Telemetry::EmitLaserScans(exec::Duration now, int64_t stamp_ns, const tasks::ScanMsg& scan) {
  // The URG-04LX's own beams (scip_protocol.h): steps kUrgFirstStep..kUrgLastStep, the front at
  // kUrgFrontStep, kUrgStepsPerRev to the turn.
  constexpr int kBeams = hal::urg::kUrgLastStep - hal::urg::kUrgFirstStep + 1;
  constexpr double kStep_rad = 2.0 * M_PI / hal::urg::kUrgStepsPerRev;
  constexpr double kFirst_rad = (hal::urg::kUrgFirstStep - hal::urg::kUrgFrontStep) * kStep_rad;
  const struct {
    uint32_t begin, end;
    const algorithms::Pose2d* mount;
    const char* frame;
    const char* topic;
    bridge::Topic bridge_topic;
  } lasers[2] = {
      {0, scan.front_count, &front_mount_, "laser_front", "/scan_front", bridge::Topic::kScanFront},
      {scan.front_count, scan.count, &rear_mount_, "laser_rear", "/scan_rear",
       bridge::Topic::kScanRear}};
  for (const auto& l : lasers) {
    laser_xs_.clear();
    laser_ys_.clear();
    const double c = std::cos(l.mount->yaw_rad), s = std::sin(l.mount->yaw_rad);
    for (uint32_t i = l.begin; i < l.end && i < scan.count; ++i) {
      const double dx = scan.x_m[i] - l.mount->x_m, dy = scan.y_m[i] - l.mount->y_m;
      laser_xs_.push_back(static_cast<float>(c * dx + s * dy));
      laser_ys_.push_back(static_cast<float>(-s * dx + c * dy));
    }
    SerializeLaserScanIn(stamp_ns, l.frame, laser_xs_.data(), laser_ys_.data(),
                         static_cast<uint32_t>(laser_xs_.size()), kBeams, kFirst_rad, kStep_rad,
                         range_min_m_, range_max_m_, &buffer_);
    Emit(l.topic, l.bridge_topic, LaserScanType(), now, stamp_ns);
  }
}

void Telemetry::SendHealth(int64_t stamp_ns) {
  std::vector<bridge::Diagnostic> statuses;
  const exec::FrameStats& f = executive_->frame_stats();
  bridge::Diagnostic ex{"toponav: executive", 0, "frames on time", {}};
  if (f.missed_frames > last_missed_frames_) {
    ex.level = 1;
    ex.message = std::to_string(f.missed_frames - last_missed_frames_) + " frames missed";
  }
  last_missed_frames_ = f.missed_frames;
  ex.values = {{"frames", std::to_string(f.frames)},
               {"missed_frames", std::to_string(f.missed_frames)},
               {"lateness_us_p99", std::to_string(f.lateness_ns.Percentile(0.99) / 1000)}};
  statuses.push_back(std::move(ex));
  const std::vector<exec::TaskSpec>& table = executive_->table();
  const std::vector<exec::TaskStats>& stats = executive_->task_stats();
  for (size_t i = 0; i < table.size() && i < stats.size(); ++i) {
    const exec::TaskStats& t = stats[i];
    bridge::Diagnostic d{"toponav: task " + table[i].name, 0, "within budget", {}};
    if (t.overruns > last_overruns_[i]) {
      d.level = 1;
      d.message = std::to_string(t.overruns - last_overruns_[i]) + " overruns";
    }
    last_overruns_[i] = t.overruns;
    d.values = {{"releases", std::to_string(t.releases)},
                {"overruns", std::to_string(t.overruns)},
                {"skips", std::to_string(t.skips)},
                {"cpu_us_p99", std::to_string(t.cpu_ns.Percentile(0.99) / 1000)},
                {"budget_us", std::to_string(table[i].budget_us)}};
    statuses.push_back(std::move(d));
  }
  if (health_.has_value()) {
    const tasks::HealthMsg& h = health_.value();
    bridge::Diagnostic b{"toponav: base",
                         h.low_battery ? uint8_t{1} : uint8_t{0},
                         h.low_battery ? "battery low" : "ok",
                         {}};
    b.values = {{"battery_percent", std::to_string(h.battery_percent)},
                {"frames_ok", std::to_string(h.base_frames_ok)},
                {"checksum_errors", std::to_string(h.base_checksum_errors)},
                {"distance_m", std::to_string(h.distance_m)}};
    statuses.push_back(std::move(b));
  }
  const bridge::BridgeStats bs = bridge_->stats();
  const uint64_t dropped = bs.dropped_full + bs.dropped_oversize;
  bridge::Diagnostic br{"toponav: ros bridge",
                        dropped > 0 ? uint8_t{1} : uint8_t{0},
                        dropped > 0 ? "messages dropped" : "ok",
                        {}};
  br.values = {{"sent", std::to_string(bs.sent)},
               {"published", std::to_string(bs.published)},
               {"dropped_full", std::to_string(bs.dropped_full)},
               {"dropped_offline", std::to_string(bs.dropped_offline)},
               {"goals_in", std::to_string(bs.goals_in)},
               {"refused_in", std::to_string(bs.refused_in)}};
  statuses.push_back(std::move(br));
  bridge::SerializeDiagnostics(statuses, stamp_ns, &buffer_);
  bridge_->Send(bridge::Topic::kHealth, stamp_ns, buffer_);
}

}  // namespace toponav::app
