// The controller the nav task drives each goal with, behind one interface (as Nav2's
// nav2_core::Controller): the thesis's reactive navigator (chapter 2) or the A* + DWA baseline
// (section 2.5). The nav task owns the goal sequence, progress and the goal's end; a controller
// turns the goal, the scan and the guide into a velocity. MakeGoalController builds the one the
// config names; nothing is allocated after construction.
//
// A* + DWA with astar_dwa.defer_plan: A* runs on a worker (exec/worker.h), over a copy of the
// costmap handed over after the controller's step that asked for a plan (HandOverPlan) and taken
// at the next release (TakePlan, waiting there if it is not done), so that what the controller
// sees never depends on the worker's speed and replay stays bit-exact; DWA follows the previous
// path meanwhile.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/navigation/astar_dwa_navigator.h"
#include "algorithms/navigation/reactive_navigator.h"
#include "tasks/messages.h"
#include "tasks/nav/nav_messages.h"

namespace toponav::tasks {

enum class NavController : uint8_t { kReactive = 0, kAstarDwa = 1 };

class GoalController {
 public:
  virtual ~GoalController() = default;
  // A new goal in the controller's frame; `any_heading`: arrived on position alone. Drops the
  // guide.
  virtual void SetGoal(const algorithms::Pose2d& goal, bool any_heading) = 0;
  // A route to the current goal whose points the controller takes as waypoints (empty: none).
  virtual void SetGuide(std::span<const algorithms::Pose2d> route) = 0;
  // A new merged scan, seen from `robot`.
  virtual void OnScan(const algorithms::Pose2d& robot, const ScanMsg& scan, int64_t now_ns) = 0;
  virtual algorithms::NavCommand Step(const algorithms::Pose2d& robot, const OdometryMsg& odom,
                                      int64_t now_ns) = 0;
  // The controller's part of the nav status: its waypoint and what it avoids.
  virtual void FillStatus(NavStatusMsg* status) const = 0;
  // Work on a worker between releases: taken at the start of a step, handed over at its end.
  virtual void TakePlan() {}
  virtual void HandOverPlan() {}
  // What the pictures draw: the reactive navigator's disks, A*'s path (null: the other one).
  virtual const algorithms::ReactiveNavigator* reactive() const { return nullptr; }
  virtual const algorithms::AstarDwaNavigator* astar_dwa() const { return nullptr; }
};

std::unique_ptr<GoalController> MakeGoalController(NavController which,
                                                   const algorithms::ReactiveParams& reactive,
                                                   const algorithms::AstarDwaParams& astar_dwa,
                                                   const algorithms::Pose2d& origin);

}  // namespace toponav::tasks
