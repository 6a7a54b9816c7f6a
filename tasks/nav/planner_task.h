// planner: routes the robot through a tour of goal poses over the topological map (thesis
// section 5.7, algorithms/topomap/route_planner.h), one goal at a time: the route to the current
// goal, with the headings of eq. 5.5, goes to nav; when nav reports that route done (arrived or
// failed), the next goal is routed from where the localization says the robot is.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    map_pose (MapPoseMsg), nav (NavStatusMsg: the route's end); with operator goals,
//             operator (OperatorMsg): each new goal preempts the goal being routed and replaces
//             the rest of the tour (RViz's 2D Nav Goal), up to kMaxOperatorGoals in a run
//   outputs   route (RouteMsg)
//   behaviour plans once the localization has a pose; replans every kRetryPeriod while no route
//             is found (kDegraded, no progress for nav) and gives a goal up after
//             kMaxPlanAttempts, whatever the row's rate (1 Hz; 5 Hz with operator goals); the
//             route is republished unchanged while nav drives it, and after the last goal.
// Everything is sized at construction; Step does not allocate.
#pragma once

#include <vector>

#include "algorithms/localization/reference_map.h"
#include "algorithms/topomap/route_planner.h"
#include "exec/task.h"
#include "tasks/messages.h"
#include "tasks/nav/nav_messages.h"

namespace toponav::tasks {

// kPreempted: an operator's goal came before it ended.
enum class TourOutcome : uint8_t {
  kPending = 0,
  kArrived = 1,
  kFailed = 2,
  kNoRoute = 3,
  kPreempted = 4
};
const char* TourOutcomeName(TourOutcome o);  // arrived | failed | no route | preempted | pending

class PlannerTask final : public exec::Task {
 public:
  static constexpr int kMaxPlanAttempts = 10;
  static constexpr exec::Duration kRetryPeriod = exec::Milliseconds(1000);  // between attempts
  static constexpr size_t kMaxOperatorGoals = 1024;

  // `planner` is owned by the caller and outlives the task; `tour` in the map frame.
  PlannerTask(algorithms::RoutePlanner* planner, std::vector<algorithms::Pose2d> tour,
              double goal_spacing_m = 1.0);
  // Read the operator channel's goals (call before Wire).
  void TakeOperatorGoals() { operator_goals_ = true; }
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  bool planned() const { return route_.count > 0; }
  // The tour goal being routed to (== tour size when the tour is over) and each goal's outcome.
  size_t tour_index() const { return index_; }
  const std::vector<TourOutcome>& outcomes() const { return outcomes_; }
  const std::vector<algorithms::Pose2d>& tour() const { return tour_; }
  uint64_t operator_goals_refused() const { return operator_refused_; }  // beyond the maximum

 private:
  bool PlanCurrent(const MapPoseMsg& pose);  // false: no route (yet)
  void Advance(TourOutcome outcome);
  void TakeOperatorGoal(const OperatorMsg& op);

  algorithms::RoutePlanner* planner_;
  std::vector<algorithms::Pose2d> tour_;
  std::vector<TourOutcome> outcomes_;
  size_t index_ = 0;
  int attempts_ = 0;
  exec::Duration last_attempt_{-1};  // the last failed attempt (-1: none since the goal came)
  double spacing_m_;
  std::array<algorithms::Pose2d, RouteMsg::kMaxGoals> goals_{};
  exec::Reader<MapPoseMsg> pose_in_;
  exec::Reader<NavStatusMsg> nav_in_;
  exec::Reader<OperatorMsg> operator_in_;
  bool operator_goals_ = false;
  uint64_t operator_seen_ = 0;  // the operator goals taken (OperatorMsg::goals)
  uint64_t operator_refused_ = 0;
  size_t capacity_ = 0;  // tour_ and outcomes_ are reserved to it: taking a goal never allocates
  exec::Writer<RouteMsg> route_out_;
  RouteMsg route_;
  exec::Duration published_at_{-1};  // when the current route was first published
};

}  // namespace toponav::tasks
