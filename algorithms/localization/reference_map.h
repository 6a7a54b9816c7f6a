// The reference nodes localization matches against (issue "Localization", item 1): each node has
// its pose in the map frame, the laser scan seen there (its disks are built when it is used) and
// its appearance (DFC and descriptor). The robot's nodes come from the map it explored (the map
// file, exec/app/mapfile); bench loc's from the thesis protocol's survey at known poses.
#pragma once

#include <cmath>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/localization/appearance.h"

namespace toponav::algorithms {

struct ReferenceNode {
  Pose2d pose;                 // map frame
  std::vector<double> xs, ys;  // laser returns in the node's frame
  Dfc dfc;
  AppearanceDescriptor descriptor{};
};

using ReferenceMap = std::vector<ReferenceNode>;

// The node nearest (x, y) within max_m, or -1.
inline int NearestNode(std::span<const ReferenceNode> map, double x_m, double y_m, double max_m) {
  int best = -1;
  double best_d = max_m;
  for (size_t i = 0; i < map.size(); ++i) {
    const double d = std::hypot(map[i].pose.x_m - x_m, map[i].pose.y_m - y_m);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace toponav::algorithms
