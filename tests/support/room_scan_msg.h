// The L-shaped room's scan (room_scan.h) as the laser task publishes it, for the tasks' tests.
#pragma once

#include <algorithm>
#include <vector>

#include "tasks/messages.h"
#include "tests/support/room_scan.h"

namespace toponav::testing {

// The merged scan from `pose`; `fresh`: both lasers' parts are fresh.
inline tasks::ScanMsg RoomScanMsg(const algorithms::Pose2d& pose, bool fresh = true) {
  std::vector<double> xs, ys;
  RoomScan(pose, &xs, &ys);
  tasks::ScanMsg m;
  m.count = static_cast<uint32_t>(std::min(xs.size(), tasks::ScanMsg::kMaxPoints));
  for (size_t i = 0; i < m.count; ++i) {
    m.x_m[i] = static_cast<float>(xs[i]);
    m.y_m[i] = static_cast<float>(ys[i]);
  }
  m.front_fresh = m.rear_fresh = fresh;
  return m;
}

}  // namespace toponav::testing
