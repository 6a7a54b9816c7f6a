// Telemetry of a run: at 10 Hz it writes /odom, /tf and /cmd_vel to the log (when recording) and
// keeps the track (odometry and, in simulation, ground truth) and, once a second, the laser
// points in the world frame for the run picture.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/pose2d.h"
#include "exec/executive.h"
#include "exec/recorder.h"
#include "hal/sim/sim_environment.h"
#include "tasks/messages.h"

namespace toponav::app {

struct TrackPoint {
  double t_s = 0.0;
  double odom_x_m = 0.0;  // odometry mapped into the world frame through the start pose
  double odom_y_m = 0.0;
  double truth_x_m = 0.0;
  double truth_y_m = 0.0;
  uint8_t stop_reason = 0;
};

class Telemetry final : public exec::FrameObserver {
 public:
  // `recorder` and `sim` may be null. `odom_origin` is the world pose of the odom frame.
  Telemetry(const exec::ChannelBus& bus, exec::Recorder* recorder,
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
  exec::Recorder* recorder_;
  const hal::sim::SimEnvironment* sim_;
  algorithms::Pose2d origin_;
  int every_frames_;
  std::vector<TrackPoint> track_;
  std::vector<std::pair<float, float>> laser_points_;
  std::vector<uint8_t> buffer_;
  uint64_t last_scan_seq_ = 0;
  int64_t stop_frames_ = 0;
};

struct PictureInput {
  std::string title;
  const algorithms::OccupancyGrid* world = nullptr;  // may be null (robot runs)
  const std::vector<TrackPoint>* track = nullptr;
  const std::vector<std::pair<float, float>>* laser_points = nullptr;
  std::vector<algorithms::Pose2d> goals;
  bool has_truth = false;
  // Navigation extras (world frame): the obstacles that appeared during the run (x, y, r; a
  // polygon's bounding circle), the controller's covering disks at the end, the A* path.
  std::vector<std::array<double, 3>> appeared;
  std::vector<std::array<double, 3>> disks;
  std::vector<algorithms::Pose2d> path;
};

// Draws the world (walls dark), laser points (red), ground truth (green), odometry (blue, dark
// red where the safety task held the robot), goals (orange arrows) and a 1 m grid.
bool WriteRunPng(const std::string& path, const PictureInput& in, std::string* error);
// The camera's last panorama, scaled up 2x.
bool WritePanoramaPng(const std::string& path, const tasks::PanoramaMsg& pano, std::string* error);

}  // namespace toponav::app
