// The navigation channels' messages: nav's status (read by guide, telemetry and the benchmarks)
// and guide's route (read by nav).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "algorithms/geometry/pose2d.h"
#include "exec/channel.h"
#include "exec/hash.h"
#include "tasks/messages.h"

namespace toponav::tasks {

// nav -> telemetry, benchmarks: where the goal sequence stands.
struct NavStatusMsg {
  uint32_t goal_index = 0;  // the goal being driven to (== goals total when done)
  uint32_t goals_total = 0;
  uint32_t arrived = 0;
  uint32_t failed = 0;
  uint8_t state = 0;  // algorithms::NavState
  bool done = false;
  double waypoint_x_m = 0.0;  // odom frame
  double waypoint_y_m = 0.0;
  double waypoint_yaw_rad = 0.0;
  uint32_t obstacles = 0;  // disks (reactive) or path cells (A* + DWA)
  double goal_x_m = 0.0;   // the goal being driven to, in nav's frame (for guide)
  double goal_y_m = 0.0;
  bool last_arrived = false;  // the goal that ended last arrived (a route's last: its goal)

  void HashInto(exec::Hasher& h) const {
    h.Add(goal_index);
    h.Add(goals_total);
    h.Add(arrived);
    h.Add(failed);
    h.Add(state);
    h.Add(done);
    h.Add(waypoint_x_m);
    h.Add(waypoint_y_m);
    h.Add(waypoint_yaw_rad);
    h.Add(obstacles);
    h.Add(goal_x_m);
    h.Add(goal_y_m);
    h.Add(last_arrived);
  }
};
inline constexpr const char* kChannelNav = "nav";

// guide -> nav: the route to the current goal, in nav's frame.
struct GuideMsg {
  static constexpr size_t kMaxPoints = 384;
  uint32_t goal_index = 0;  // nav's goal it leads to
  uint32_t route_id = 0;    // changes with every new route
  uint8_t search = 0;       // algorithms::RouteSearch of the latest search
  uint32_t count = 0;       // route points; 0: no route
  std::array<float, kMaxPoints> x_m{}, y_m{}, yaw_rad{};

  void HashInto(exec::Hasher& h) const {
    h.Add(goal_index);
    h.Add(route_id);
    h.Add(search);
    h.Add(count);
    const size_t n = count < kMaxPoints ? count : kMaxPoints;
    h.AddBytes(x_m.data(), sizeof(float) * n);
    h.AddBytes(y_m.data(), sizeof(float) * n);
    h.AddBytes(yaw_rad.data(), sizeof(float) * n);
  }
};
inline constexpr const char* kChannelGuide = "guide";

// nav's and guide's frame: the localized map pose when `map_pose` is wired, else odometry.
inline algorithms::Pose2d NavFramePose(const exec::Reader<OdometryMsg>& odom,
                                       const exec::Reader<MapPoseMsg>& map_pose,
                                       bool use_map_pose) {
  if (use_map_pose) {
    const MapPoseMsg& m = map_pose.value();
    return {m.x_m, m.y_m, m.yaw_rad};
  }
  const OdometryMsg& o = odom.value();
  return {o.x_m, o.y_m, o.yaw_rad};
}

}  // namespace toponav::tasks
