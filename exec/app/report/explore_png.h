// map.png of an exploration: the topological map the robot made (nodes at their estimated
// poses, edges), each node's view shaded by overlap as in thesis figure 3.4 (lighter: seen from
// more nodes), what stayed unseen of the seeable area (pink), the walls and the true track;
// cropped to the seeable area, with axes in metres.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/pose2d.h"

namespace toponav::app::report {

struct ExplorePicture {
  std::string title;
  const algorithms::OccupancyGrid* world = nullptr;
  // The coverage grid: 0 unseeable, 1 seeable not seen, 2 seen; and per cell the nodes' views.
  const std::vector<uint8_t>* cover = nullptr;
  const std::vector<uint16_t>* overlap = nullptr;
  int width = 0, height = 0;
  double cell_m = 0.1, origin_x_m = 0.0, origin_y_m = 0.0;
  std::vector<algorithms::Pose2d> nodes;  // world frame (estimates)
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  std::vector<algorithms::Pose2d> track;  // world frame (truth)
};

bool WriteExplorePng(const std::string& path, const ExplorePicture& in, std::string* error);

}  // namespace toponav::app::report
