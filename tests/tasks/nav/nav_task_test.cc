// nav alone: zero until odometry and a scan arrive, drives towards the goal, ends a goal it has
// reached, fails one it makes no progress on, and takes its goals from a route when routed.
#include "tasks/nav/nav_task.h"

#include <gtest/gtest.h>

#include "tests/support/alloc_counter.h"
#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

struct NavRig {
  explicit NavRig(NavTaskParams p) : task(p) {}
  NavTask task;
  TaskHarness h{&task, "drive"};
  exec::Writer<OdometryMsg> odom = h.Input<OdometryMsg>(kChannelOdom);
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  void Feed(int64_t frame, const OdometryMsg& o) {
    odom.Publish(o, TaskHarness::At(frame, 40));
    scan.Publish(ScanMsg{}, TaskHarness::At(frame, 40));  // open space: no returns
  }
  exec::StepStatus Step(int64_t frame) { return h.Step(frame, 40); }
  const VelocityMsg& cmd() const { return h.Output<VelocityMsg>(kChannelCmdVel).value(); }
  const NavStatusMsg& status() const { return h.Output<NavStatusMsg>(kChannelNav).value(); }
};

NavTaskParams OneGoal(double x_m, double y_m, double yaw_rad) {
  NavTaskParams p;
  p.goals = {{x_m, y_m, yaw_rad}};
  p.progress_timeout_s = 2.0;
  return p;
}

TEST(NavTask, ZeroUntilOdometryAndScan) {
  NavRig r(OneGoal(1.0, 0.0, 0.0));
  EXPECT_EQ(r.Step(0), exec::StepStatus::kNoInput);
  EXPECT_EQ(r.cmd().v_mps, 0.0);
  EXPECT_EQ(r.status().goals_total, 1U);
}

TEST(NavTask, DrivesTowardsAGoalAhead) {
  NavRig r(OneGoal(2.0, 0.0, 0.0));
  r.Feed(0, {});
  EXPECT_EQ(r.Step(0), exec::StepStatus::kOk);
  EXPECT_GT(r.cmd().v_mps, 0.0);
  EXPECT_EQ(r.status().goal_index, 0U);
}

TEST(NavTask, AGoalReachedEndsArrivedAndTheRobotStops) {
  NavRig r(OneGoal(0.02, 0.0, 0.0));
  for (int64_t f = 0; f < 5; ++f) {
    r.Feed(f, {});
    (void)r.Step(f);
  }
  EXPECT_EQ(r.task.arrived(), 1U);
  EXPECT_TRUE(r.status().done);
  EXPECT_EQ(r.cmd().v_mps, 0.0);
  EXPECT_EQ(r.task.results()[0].outcome, GoalOutcome::kArrived);
}

TEST(NavTask, NoProgressForTheTimeoutFailsTheGoal) {
  NavRig r(OneGoal(2.0, 0.0, 0.0));
  for (int64_t f = 0; f < 100; ++f) {  // 4 s, the robot never moves
    r.Feed(f, {});
    (void)r.Step(f);
  }
  EXPECT_EQ(r.task.failed(), 1U);
  EXPECT_EQ(r.task.results()[0].outcome, GoalOutcome::kNoProgress);
  EXPECT_NEAR(r.task.results()[0].end_s, 2.04, 0.05);
  EXPECT_EQ(r.cmd().v_mps, 0.0);
}

TEST(NavTask, RoutedTaskWaitsForARouteAndTakesItsGoals) {
  NavTaskParams p;
  p.route_input = true;
  p.use_map_pose = true;
  NavRig r(p);
  auto pose = r.h.Input<MapPoseMsg>(kChannelMapPose);
  auto route = r.h.Input<RouteMsg>(kChannelRoute);
  r.Feed(0, {});
  pose.Publish(MapPoseMsg{}, exec::Duration(0));
  EXPECT_EQ(r.Step(0), exec::StepStatus::kNoInput);
  RouteMsg m;
  m.id = 1;
  m.count = 2;
  m.x_m[0] = 1.0;
  m.x_m[1] = 2.0;
  route.Publish(m, TaskHarness::At(1, 40));
  r.Feed(1, {});
  EXPECT_EQ(r.Step(1), exec::StepStatus::kOk);
  EXPECT_EQ(r.task.goals_total(), 2U);
  EXPECT_GT(r.cmd().v_mps, 0.0);
}

// The rare paths allocate nothing either: a new route replacing the goals, a goal that fails,
// the last goal ending.
TEST(NavTask, NewRoutesAndFailingGoalsAllocateNothing) {
  NavTaskParams p;
  p.route_input = true;
  p.use_map_pose = true;
  p.progress_timeout_s = 0.5;
  NavRig r(p);
  auto pose = r.h.Input<MapPoseMsg>(kChannelMapPose);
  auto route = r.h.Input<RouteMsg>(kChannelRoute);
  RouteMsg m;
  m.id = 1;
  m.count = 3;
  for (uint32_t i = 0; i < m.count; ++i) m.x_m[i] = 1.0 + i;
  route.Publish(m, exec::Duration(0));
  pose.Publish(MapPoseMsg{}, exec::Duration(0));
  r.Feed(0, {});
  (void)r.Step(0);  // the first route: the controller warms up
  int64_t allocations = 0;
  {
    testing::ScopedAllocationCount count;
    for (int64_t f = 1; f < 60; ++f) {  // goals fail for no progress, one after the other
      if (f == 20) {
        m.id = 2;  // a longer route replaces the sequence
        m.count = RouteMsg::kMaxGoals;
        route.Publish(m, TaskHarness::At(f, 40));
      }
      pose.Publish(MapPoseMsg{}, TaskHarness::At(f, 40));
      r.Feed(f, {});
      (void)r.Step(f);
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(r.task.goals_total(), RouteMsg::kMaxGoals);
  EXPECT_GT(r.task.failed(), 0U);
}

// With a guide, nav reports its goal for the guide, and progress along the guide's route keeps a
// goal alive while the straight distance to it grows (a detour); without allocating.
TEST(NavTask, ProgressAlongTheGuidesRouteKeepsAGoalAlive) {
  NavTaskParams p = OneGoal(0.0, 3.0, 0.0);
  p.guide = true;
  p.progress_timeout_s = 1.0;
  NavRig r(p);
  auto guide = r.h.Input<GuideMsg>(kChannelGuide);
  r.Feed(0, {});
  (void)r.Step(0);
  EXPECT_DOUBLE_EQ(r.status().goal_y_m, 3.0);
  // A detour: out along x and back; the robot moves along it, away from the goal at first.
  GuideMsg m;
  m.route_id = 2;
  for (int i = 0; i <= 20; ++i) {
    m.x_m[m.count] = 0.2f * static_cast<float>(i), m.y_m[m.count++] = 0.0f;
  }
  for (int i = 1; i <= 15; ++i) {
    m.x_m[m.count] = 4.0f - 0.27f * static_cast<float>(i),
    m.y_m[m.count++] = 0.2f * static_cast<float>(i);
  }
  m.x_m[m.count - 1] = 0.0f, m.y_m[m.count - 1] = 3.0f;
  guide.Publish(m, TaskHarness::At(2, 40));
  int64_t allocations = 0;
  {
    testing::ScopedAllocationCount count;
    for (int64_t f = 2; f < 100; ++f) {  // 4 s along x: the goal gets further away
      OdometryMsg o;
      o.x_m = 0.04 * static_cast<double>(f - 2);
      r.Feed(f, o);
      (void)r.Step(f);
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(r.task.failed(), 0U) << "progress along the route counts";
}

}  // namespace
}  // namespace toponav::tasks
