// The ROS bridge's part in a session (session_internal.h): starting it, its latched messages,
// its figures, and pacing a run to the wall clock.

#include <algorithm>
#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include "exec/app/mapfile/map_tools.h"
#include "exec/app/ros/bridge_messages.h"
#include "exec/app/session/ros_messages.h"
#include "exec/app/session/session_internal.h"
#include "exec/atomic_file.h"
#include "exec/clock.h"

namespace toponav::app::internal {
std::unique_ptr<bridge::RosBridge> StartBridge(const Config& config, bool on_map, bool clock,
                                               exec::Status* status) {
  bridge::BridgeOptions options;
  options.accept_cmd_vel = config.ros.accept_cmd_vel;
  options.accept_goals = on_map;
  options.accept_initial_pose = on_map;
  options.publish_clock = clock;
  return bridge::RosBridge::Start(options, status);
}

std::vector<uint8_t> StaticFramesMessage(const Config& config, int64_t stamp_ns) {
  const RobotConfig& r = config.robot;
  const std::vector<bridge::Mount> mounts = {
      {"laser_front", {r.laser_front_x_m, r.laser_front_y_m, r.laser_front_yaw_rad}, 0.0},
      {"laser_rear", {r.laser_rear_x_m, r.laser_rear_y_m, r.laser_rear_yaw_rad}, 0.0},
      {"camera", {0.0, 0.0, 0.0}, 0.0}};  // the omnidirectional camera on the base's axis
  std::vector<uint8_t> bytes;
  bridge::SerializeStaticTf(mounts, stamp_ns, &bytes);
  return bytes;
}

void PublishStaticFrames(bridge::RosBridge* bridge, const Config& config, int64_t stamp_ns) {
  bridge->SetLatched(bridge::Topic::kTfStatic, StaticFramesMessage(config, stamp_ns));
}

void WriteStaticFrames(exec::log::Recorder* recorder, const Config& config) {
  recorder->WriteTelemetry("/tf_static", TfType(), exec::Duration{0},
                           StaticFramesMessage(config, recorder->BagTimeNs(exec::Duration{0})));
}

bool MapGridMessage(const algorithms::TopoMap& map, const Config& config, int64_t stamp_ns,
                    std::vector<uint8_t>* out) {
  mapfile::OccupancyCells grid;
  if (!mapfile::MapOccupancy(map, 0.05, config.explore.tau_max_m, &grid).ok()) return false;
  bridge::SerializeOccupancyGrid(grid, stamp_ns, out);
  return true;
}

void PublishMap(bridge::RosBridge* bridge, const algorithms::TopoMap& map, const Config& config,
                int64_t stamp_ns) {
  std::vector<uint8_t> bytes;
  if (MapGridMessage(map, config, stamp_ns, &bytes)) {
    bridge->SetLatched(bridge::Topic::kMap, std::move(bytes));
  }
  bytes.clear();
  bridge::SerializeTopomap(map, stamp_ns, &bytes);
  bridge->SetLatched(bridge::Topic::kTopomap, std::move(bytes));
}

nlohmann::json BridgeJson(const bridge::RosBridge& bridge) {
  const bridge::BridgeStats s = bridge.stats();
  std::vector<int64_t> queue_ns;
  for (const bridge::RosBridge::Timing& t : bridge.timings()) {
    queue_ns.push_back(t.published_ns - t.queued_ns);
  }
  auto pct = [&](double q) {
    if (queue_ns.empty()) return 0.0;
    const size_t i = std::min(queue_ns.size() - 1,
                              static_cast<size_t>(q * static_cast<double>(queue_ns.size())));
    std::nth_element(queue_ns.begin(), queue_ns.begin() + static_cast<std::ptrdiff_t>(i),
                     queue_ns.end());
    return static_cast<double>(queue_ns[i]) * 1e-3;
  };
  return {{"sent", s.sent},
          {"published", s.published},
          {"dropped_full", s.dropped_full},
          {"dropped_oversize", s.dropped_oversize},
          {"dropped_offline", s.dropped_offline},
          {"goals_in", s.goals_in},
          {"initial_poses_in", s.poses_in},
          {"velocities_in", s.velocities_in},
          {"refused_in", s.refused_in},
          {"connects", s.connects},
          {"master_losses", s.master_losses},
          {"connected_at_end", s.connected},
          {"queue_latency_us_p50", pct(0.5)},
          {"queue_latency_us_p99", pct(0.99)}};
}

bool WriteBridgeTimings(const bridge::RosBridge& bridge, const std::string& path) {
  std::ostringstream out;
  out << "topic,stamp_ns,queued_mono_ns,published_mono_ns\n";
  for (const bridge::RosBridge::Timing& t : bridge.timings()) {
    out << bridge::TopicName(static_cast<bridge::Topic>(t.topic)) << ',' << t.stamp_ns << ','
        << t.queued_ns << ',' << t.published_ns << '\n';
  }
  const exec::Status s = exec::WriteFileAtomically(path, out.str(), "ROS timings");
  if (!s.ok()) spdlog::error("{}", s.message());
  return s.ok();
}

void Pacer::WaitFor(int64_t frame) {
  if (!on()) return;
  if (!started_) {  // frame 0 is now
    clock_.Restart();
    started_ = true;
  }
  const exec::Duration due(
      static_cast<int64_t>(static_cast<double>(frame) * frame_ms_ * 1e6 / speed_));
  clock_.SleepUntil(due);
  const int64_t late_ns = std::max<int64_t>(0, (clock_.Now() - due).count());
  lateness_ns_.Record(late_ns);
  if (late_ns > worst_ns_) {
    worst_ns_ = late_ns;
    worst_frame_ = frame;
  }
  if (static_cast<double>(late_ns) > frame_ms_ * 1e6 / speed_) ++missed_;
}

nlohmann::json Pacer::Json() const {
  return {{"speed", speed_},
          {"frames", lateness_ns_.count()},
          {"missed_frames", missed_},
          {"lateness_us_p50", static_cast<double>(lateness_ns_.Percentile(0.5)) * 1e-3},
          {"lateness_us_p99", static_cast<double>(lateness_ns_.Percentile(0.99)) * 1e-3},
          {"lateness_us_max", static_cast<double>(lateness_ns_.max()) * 1e-3},
          {"latest_frame", worst_frame_}};
}

}  // namespace toponav::app::internal
