// guide: keeps what the lasers have seen in a coarse grid of the goals' frame and searches a
// route over it to nav's current goal (algorithms/navigation/route_grid.h); nav's controller
// takes its waypoints from that route. Beyond the thesis: the reactive navigator alone cannot
// leave some local minima (chapter 2's open problem) nor find a goal rooms away.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    odom (OdometryMsg), scan (ScanMsg), nav (NavStatusMsg: the current goal);
//             map_pose (MapPoseMsg) with use_map_pose
//   frame     nav's: odom, or the localization's map frame with use_map_pose
//   outputs   guide (GuideMsg)
//   behaviour every new scan is marked in the grid; a search starts when nav's goal changes and
//             again every replan_s, and runs over as many steps as it needs (max_expansions
//             cells a step). The route published is the last complete one for the current goal;
//             unreachable (no route on what is known) is published too, and nav then drives as
//             if there were no guide. Nothing goes out before odometry, a scan and a goal.
// The grid and the search are sized at construction; Step does not allocate.
#pragma once

#include <cstdint>

#include "algorithms/navigation/route_grid.h"
#include "algorithms/param_table.h"
#include "exec/task.h"
#include "tasks/messages.h"
#include "tasks/nav/nav_messages.h"

namespace toponav::tasks {

struct GuideTaskParams {
  algorithms::RouteGridParams grid;
  algorithms::Pose2d origin;  // the grid's centre, in nav's frame (where the robot starts)
  bool use_map_pose = false;
  double replan_s = 1.0;
};

// The config keys of GuideTaskParams (algorithms/param_table.h).
inline algorithms::ParamRows<GuideTaskParams> GuideTaskParamRows() {
  static const algorithms::ParamRow<GuideTaskParams> kRows[] = {
      {"nav.guide_replan_s", &GuideTaskParams::replan_s, 0.1, 60.0, "s",
       "the guide plans its route again this often"},
  };
  return kRows;
}

class GuideTask final : public exec::Task {
 public:
  explicit GuideTask(const GuideTaskParams& params);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

  const algorithms::RouteGrid& grid() const { return grid_; }

 private:
  algorithms::Pose2d RobotPose() const;
  void Publish(exec::Duration now);

  GuideTaskParams params_;
  algorithms::RouteGrid grid_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Reader<MapPoseMsg> map_pose_in_;
  exec::Reader<ScanMsg> scan_in_;
  exec::Reader<NavStatusMsg> nav_in_;
  exec::Writer<GuideMsg> guide_out_;
  GuideMsg msg_;
  uint64_t last_scan_seq_ = 0;
  bool searching_goal_ = false;  // a search for the current goal was started
  uint32_t goal_index_ = 0;
  float goal_x_m_ = 0.0f, goal_y_m_ = 0.0f;
  exec::Duration search_started_{0};
};

}  // namespace toponav::tasks
