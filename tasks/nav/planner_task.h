// planner: routes the robot to a goal pose over the topological map (thesis section 5.7,
// algorithms/topomap/route_planner.h) and hands the goal sequence, with the headings of eq. 5.5,
// to nav.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    map_pose (MapPoseMsg)
//   outputs   route (RouteMsg)
//   behaviour plans once the localization has a pose; replans at 1 Hz while no route is found
//             (kDegraded, no progress for nav); the route is republished unchanged after that.
#pragma once

#include "algorithms/localization/reference_map.h"
#include "algorithms/topomap/route_planner.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class PlannerTask final : public exec::Task {
 public:
  // `planner` is owned by the caller and outlives the task.
  PlannerTask(algorithms::RoutePlanner* planner, const algorithms::Pose2d& goal,
              double goal_spacing_m = 1.0);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  bool planned() const { return route_.count > 0; }

 private:
  algorithms::RoutePlanner* planner_;
  algorithms::Pose2d goal_;
  double spacing_m_;
  std::array<algorithms::Pose2d, RouteMsg::kMaxGoals> goals_{};
  exec::Reader<MapPoseMsg> pose_in_;
  exec::Writer<RouteMsg> route_out_;
  RouteMsg route_;
};

}  // namespace toponav::tasks
