// planner alone: waits for a map pose, plans once along the node graph, republishes the same
// route, and reports a cut graph as degraded.
#include "tasks/nav/planner_task.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

// Nodes every 0.2 m along y = 0 from x = 0 to 4 m.
std::vector<algorithms::Pose2d> Corridor(double gap_from_m = 100.0) {
  std::vector<algorithms::Pose2d> nodes;
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.2 * i;
    if (x > gap_from_m && x < gap_from_m + 1.0) continue;
    nodes.push_back({x, 0.0, 0.0});
  }
  return nodes;
}

TEST(PlannerTask, WaitsForAPoseThenPlansOnce) {
  algorithms::RoutePlanner planner(Corridor());
  PlannerTask task(&planner, {{4.0, 0.0, 0.0}});
  TaskHarness h(&task, "planner");
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  MapPoseMsg p;
  pose.Publish(p, TaskHarness::At(1));
  EXPECT_EQ(h.Step(50), exec::StepStatus::kOk);
  const RouteMsg route = h.Output<RouteMsg>(kChannelRoute).value();
  EXPECT_EQ(route.id, 1U);
  ASSERT_GE(route.count, 4U);  // a goal every metre, then the goal itself
  EXPECT_DOUBLE_EQ(route.x_m[route.count - 1], 4.0);
  for (uint32_t i = 0; i + 1 < route.count; ++i) EXPECT_LT(route.x_m[i], route.x_m[i + 1]);
  p.x_m = 2.0;  // a new pose does not replan once a route exists
  pose.Publish(p, TaskHarness::At(100));
  EXPECT_EQ(h.Step(100), exec::StepStatus::kOk);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).value().id, 1U);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).seq(), 2U);
}

TEST(PlannerTask, CutGraphIsDegradedWithAnEmptyRoute) {
  algorithms::RoutePlanner planner(Corridor(1.5));
  PlannerTask task(&planner, {{4.0, 0.0, 0.0}});
  TaskHarness h(&task, "planner");
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  pose.Publish(MapPoseMsg{}, TaskHarness::At(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kDegraded);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).value().count, 0U);
  for (int i = 1; i < PlannerTask::kMaxPlanAttempts; ++i) h.Step(1000 * i);
  EXPECT_EQ(task.tour_index(), 1U);  // given up: no route to it
  EXPECT_EQ(task.outcomes()[0], TourOutcome::kNoRoute);
}

// A tour: the next goal is routed from the robot's pose once nav says the route is done, and
// not on a status older than the route.
TEST(PlannerTask, ATourRoutesEachGoalWhenTheLastRouteIsDone) {
  algorithms::RoutePlanner planner(Corridor());
  PlannerTask task(&planner, {{4.0, 0.0, 0.0}, {1.0, 0.0, M_PI}});
  TaskHarness h(&task, "planner");
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  auto nav = h.Input<NavStatusMsg>(kChannelNav);
  NavStatusMsg done;
  done.done = true;
  done.arrived = 1;
  done.goals_total = 1;
  nav.Publish(done, TaskHarness::At(0));  // a finished earlier route: not this one
  pose.Publish(MapPoseMsg{}, TaskHarness::At(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kOk);
  const RouteMsg first = h.Output<RouteMsg>(kChannelRoute).value();
  EXPECT_EQ(first.id, 1U);
  EXPECT_DOUBLE_EQ(first.x_m[first.count - 1], 4.0);
  done.goals_total = first.count;
  done.arrived = first.count - 1;
  done.failed = 1;  // a waypoint on the way given up: the goal itself, the last, arrived
  done.last_arrived = true;
  nav.Publish(done, TaskHarness::At(0));  // stamped with the route: older than it, ignored
  h.Step(1000);
  EXPECT_EQ(task.tour_index(), 0U);
  MapPoseMsg at_goal;
  at_goal.x_m = 4.0;
  pose.Publish(at_goal, TaskHarness::At(1500));
  nav.Publish(done, TaskHarness::At(1500));
  h.Step(2000);
  EXPECT_EQ(task.tour_index(), 1U);
  EXPECT_EQ(task.outcomes()[0], TourOutcome::kArrived);
  const RouteMsg second = h.Output<RouteMsg>(kChannelRoute).value();
  EXPECT_EQ(second.id, 2U);
  EXPECT_DOUBLE_EQ(second.x_m[second.count - 1], 1.0);
  EXPECT_DOUBLE_EQ(second.yaw_rad[second.count - 1], M_PI);
  EXPECT_GT(second.x_m[0], second.x_m[second.count - 1]);  // from x = 4 back to x = 1
  done.goals_total = second.count;
  done.last_arrived = false;  // the goal itself was given up
  nav.Publish(done, TaskHarness::At(2500));
  h.Step(3000);
  EXPECT_EQ(task.tour_index(), 2U);
  EXPECT_EQ(task.outcomes()[1], TourOutcome::kFailed);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).value().id, 2U);  // the last route stays
}

// RViz's 2D Nav Goal: an operator goal preempts the goal being driven and replaces the rest of
// the tour; a run without a tour waits for one.
TEST(PlannerTask, AnOperatorGoalPreemptsTheTourAndIsRoutedAtOnce) {
  algorithms::RoutePlanner planner(Corridor());
  PlannerTask task(&planner, {{4.0, 0.0, 0.0}, {3.0, 0.0, 0.0}});
  task.TakeOperatorGoals();
  TaskHarness h(&task, "planner");
  ASSERT_TRUE(h.wire_status.ok());
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  auto op = h.Input<OperatorMsg>(kChannelOperator);
  pose.Publish(MapPoseMsg{}, TaskHarness::At(0));
  op.Publish(OperatorMsg{}, TaskHarness::At(0));  // no goal yet
  h.Step(0);
  EXPECT_DOUBLE_EQ(h.Output<RouteMsg>(kChannelRoute).value().x_m[0], 1.0);  // towards x = 4
  OperatorMsg goal;
  goal.goals = 1;
  goal.goal_x_m = 2.0;
  goal.goal_yaw_rad = M_PI;
  op.Publish(goal, TaskHarness::At(50));
  h.Step(50);
  const RouteMsg r = h.Output<RouteMsg>(kChannelRoute).value();
  EXPECT_EQ(r.id, 2U);
  EXPECT_DOUBLE_EQ(r.x_m[r.count - 1], 2.0);
  EXPECT_DOUBLE_EQ(r.yaw_rad[r.count - 1], M_PI);
  ASSERT_EQ(task.tour().size(), 2U);  // the goal at x = 3 is gone
  EXPECT_EQ(task.outcomes()[0], TourOutcome::kPreempted);
  EXPECT_EQ(task.tour_index(), 1U);
  h.Step(100);  // the same count again: not a new goal
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).value().id, 2U);
}

TEST(PlannerTask, WithNoTourItWaitsForAnOperatorGoal) {
  algorithms::RoutePlanner planner(Corridor());
  PlannerTask task(&planner, {});
  task.TakeOperatorGoals();
  TaskHarness h(&task, "planner");
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  auto op = h.Input<OperatorMsg>(kChannelOperator);
  pose.Publish(MapPoseMsg{}, TaskHarness::At(0));
  op.Publish(OperatorMsg{}, TaskHarness::At(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kOk);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).value().count, 0U);  // nothing to drive
  OperatorMsg goal;
  goal.goals = 1;
  goal.goal_x_m = 3.0;
  op.Publish(goal, TaskHarness::At(10));
  h.Step(10);
  const RouteMsg r = h.Output<RouteMsg>(kChannelRoute).value();
  ASSERT_GT(r.count, 0U);
  EXPECT_DOUBLE_EQ(r.x_m[r.count - 1], 3.0);
}

// At 5 Hz (a run with operator goals) a goal with no route is still tried once a second, and
// given up after kMaxPlanAttempts seconds, not kMaxPlanAttempts releases.
TEST(PlannerTask, RetriesOnceASecondWhateverItsRate) {
  algorithms::RoutePlanner planner(Corridor(1.5));
  PlannerTask task(&planner, {{4.0, 0.0, 0.0}});
  TaskHarness h(&task, "planner");
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  pose.Publish(MapPoseMsg{}, TaskHarness::At(0));
  int64_t frame = 0;
  for (; frame < 50 * PlannerTask::kMaxPlanAttempts && task.tour_index() == 0; frame += 10) {
    EXPECT_EQ(h.Step(frame), exec::StepStatus::kDegraded);  // 200 ms releases
  }
  EXPECT_EQ(task.outcomes()[0], TourOutcome::kNoRoute);
  // The 10th attempt is at 9 s (frame 450): 46 releases, not 10.
  EXPECT_EQ(frame, 50 * (PlannerTask::kMaxPlanAttempts - 1) + 10);
}

}  // namespace
}  // namespace toponav::tasks
