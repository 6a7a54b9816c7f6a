// Telemetry of a run: every `every_frames` frames (10 Hz) it writes /odom, /tf and /cmd_vel to the
// log (when recording) and keeps the track (odometry and, in simulation, ground truth) and, once
// a second, the laser points in the world frame for the run picture (report/run_png.h).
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

 private:
  algorithms::Pose2d ToWorld(double x, double y, double yaw) const;

  exec::Reader<tasks::OdometryMsg> odom_;
  exec::Reader<tasks::VelocityMsg> safe_cmd_;
  exec::Reader<tasks::ScanMsg> scan_;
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
