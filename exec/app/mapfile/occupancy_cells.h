// An occupancy grid in ROS's convention (nav_msgs/OccupancyGrid): row-major from the lower-left
// cell, -1 unknown, 0 free, 100 occupied. Plain C++17, so that the ROS bridge's C++17 files can
// take it.
#pragma once

#include <cstdint>
#include <vector>

namespace toponav::app::mapfile {

struct OccupancyCells {
  int width = 0, height = 0;
  double cell_m = 0.05;
  double origin_x_m = 0.0, origin_y_m = 0.0;  // the lower-left corner of cell (0, 0), map frame
  std::vector<int8_t> cells;
};

}  // namespace toponav::app::mapfile
