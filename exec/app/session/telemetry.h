// Telemetry of a run: every `every_frames` frames (10 Hz) it writes /odom, /tf (odom -> base_link)
// and /cmd_vel to the log (when recording); /scan (sensor_msgs/LaserScan, the merged 360 degree
// scan) when a new scan came; /toponav/map_pose (PoseWithCovarianceStamped) and /tf map -> odom
// when localization gave a new map pose (while exploring, map -> odom as the identity);
// /toponav/route (nav_msgs/Path, in map when localizing, else odom) when the route changed. Stamps
// are frame times from the recorder's fixed epoch. It and keeps the track (odometry and, in
// simulation, ground truth) and, once a second, the laser points in the world frame for the run
// picture (report/run_png.h). Each laser's scan goes out in its own frame too (/scan_front,
// /scan_rear, with SetMounts). With a ROS bridge (SetBridge) it hands the same messages to the
// bridge, and for the bridge alone /clock (simulation and replay) and, once a second,
// /toponav/health (diagnostic_msgs/DiagnosticArray: the executive, each task, the base).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/pose2d.h"
#include "exec/app/config/config.h"
#include "exec/app/report/run_png.h"
#include "exec/app/ros/ros_bridge.h"
#include "exec/executive.h"
#include "exec/log/recorder.h"
#include "hal/sim/sim_environment.h"
#include "tasks/messages.h"

namespace toponav::app {

using report::TrackPoint;

class Telemetry final : public exec::FrameObserver {
 public:
  // `recorder` and `sim` may be null. `odom_origin` is the world pose of the odom frame.
  Telemetry(const exec::ChannelBus& bus, exec::log::Recorder* recorder,
            const hal::sim::SimEnvironment* sim, algorithms::Pose2d odom_origin, int every_frames,
            size_t expected_points);
  void OnFrameEnd(int64_t frame, exec::Duration now, const std::vector<uint64_t>& hashes) override;

  const std::vector<TrackPoint>& track() const { return track_; }
  const std::vector<std::pair<float, float>>& laser_points() const { return laser_points_; }
  int64_t stop_frames() const { return stop_frames_; }
  // The laser's range for /scan (explore.tau_max_m): points beyond are not beams.
  void SetScanRange(double range_min_m, double range_max_m) {
    range_min_m_ = range_min_m;
    range_max_m_ = range_max_m;
  }
  static constexpr int kScanBins = 720;  // 0.5 degree beams
  // Also publish through `bridge` (null: off); `executive` for the health report; `clock`:
  // publish /clock (the run's time is not the wall clock).
  void SetBridge(bridge::RosBridge* bridge, const Config& config, const exec::Executive* executive,
                 bool clock);
  // The lasers' mounts, for each laser's own scan (/scan_front, /scan_rear in its frame).
  void SetMounts(const Config& config);
  // Stamps count from this epoch when there is no recorder (the recorder's otherwise).
  void SetEpochNs(int64_t epoch_ns) { epoch_ns_ = epoch_ns; }
  // An explore mission: its map's frame is the odom frame at the mission's start, so until a map
  // pose exists /tf carries map -> odom as the identity (RViz's fixed frame `map` then reaches
  // every scan, the route and the growing /map).
  void SetExploring(bool exploring) { exploring_ = exploring; }

 private:
  algorithms::Pose2d ToWorld(double x, double y, double yaw) const;
  void RecordTrack(int64_t frame, exec::Duration now, const tasks::OdometryMsg& o);
  int64_t BagTimeNs(exec::Duration now) const {
    return recorder_ != nullptr ? recorder_->BagTimeNs(now) : now.count() + epoch_ns_;
  }
  // To the log and the bridge, whichever there are.
  void Emit(const char* topic, bridge::Topic bridge_topic, const exec::log::RosMessageType& type,
            exec::Duration now, int64_t stamp_ns);
  void EmitLaserScans(exec::Duration now, int64_t stamp_ns, const tasks::ScanMsg& scan);
  void SendHealth(int64_t stamp_ns);

  exec::Reader<tasks::OdometryMsg> odom_;
  exec::Reader<tasks::VelocityMsg> safe_cmd_;
  exec::Reader<tasks::ScanMsg> scan_;
  exec::Reader<tasks::MapPoseMsg> map_pose_;
  exec::Reader<tasks::RouteMsg> route_;
  exec::Reader<tasks::HealthMsg> health_;
  uint64_t written_scan_seq_ = 0, written_map_pose_seq_ = 0;
  uint32_t written_route_id_ = 0;
  double range_min_m_ = 0.02, range_max_m_ = 5.6;
  exec::log::Recorder* recorder_;
  const hal::sim::SimEnvironment* sim_;
  algorithms::Pose2d origin_;
  int every_frames_;
  std::vector<TrackPoint> track_;
  std::vector<std::pair<float, float>> laser_points_;
  std::vector<uint8_t> buffer_;
  int64_t epoch_ns_ = exec::log::Recorder::kFixedEpochNs;
  bridge::RosBridge* bridge_ = nullptr;
  const exec::Executive* executive_ = nullptr;
  bool clock_ = false;
  bool exploring_ = false;
  algorithms::Pose2d front_mount_, rear_mount_;
  std::vector<float> laser_xs_, laser_ys_;  // one laser's points in its frame
  std::vector<int64_t> last_overruns_;      // per task, at the last health report
  int64_t last_missed_frames_ = 0;
  uint64_t last_scan_seq_ = 0;
  int64_t stop_frames_ = 0;
};

}  // namespace toponav::app
