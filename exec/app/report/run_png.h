// The run picture (run.png) and the camera's last panorama (panorama.png): what a person looks
// at after a run rather than reading summary.json.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/pose2d.h"
#include "tasks/messages.h"

namespace toponav::app::report {

struct TrackPoint {
  double t_s = 0.0;
  double odom_x_m = 0.0;  // odometry mapped into the world frame through the start pose
  double odom_y_m = 0.0;
  double truth_x_m = 0.0;
  double truth_y_m = 0.0;
  uint8_t stop_reason = 0;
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
// The last panorama, twice its size, with `caption` (where and when it was taken) above and the
// bearing of its columns (degrees) below.
bool WritePanoramaPng(const std::string& path, const tasks::PanoramaMsg& pano,
                      const std::string& caption, std::string* error);

}  // namespace toponav::app::report
