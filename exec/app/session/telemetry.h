// Telemetry of a run: every `every_frames` frames (10 Hz) it writes /odom, /tf (odom -> base_link)
// and /cmd_vel to the log (when recording); /scan (sensor_msgs/LaserScan, the merged 360 degree
// scan) when a new scan came; /toponav/map_pose (PoseWithCovarianceStamped) and /tf map -> odom
// when localization gave a new map pose; /toponav/route (nav_msgs/Path, in map when localizing,
// else odom) when the route changed. Stamps are frame times from the recorder's fixed epoch. It and
// keeps the track (odometry and, in simulation, ground truth) and, once a second, the laser points
// in the world frame for the run picture (report/run_png.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/pose2d.h"
#include "exec/app/report/run_png.h"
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

 private:
  algorithms::Pose2d ToWorld(double x, double y, double yaw) const;

  exec::Reader<tasks::OdometryMsg> odom_;
  exec::Reader<tasks::VelocityMsg> safe_cmd_;
  exec::Reader<tasks::ScanMsg> scan_;
  exec::Reader<tasks::MapPoseMsg> map_pose_;
  exec::Reader<tasks::RouteMsg> route_;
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
  uint64_t last_scan_seq_ = 0;
  int64_t stop_frames_ = 0;
};

}  // namespace toponav::app
