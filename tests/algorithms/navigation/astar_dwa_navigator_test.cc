// The baseline: A* with the target-orientation heuristic (eq. A.1), then DWA.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/navigation/astar_dwa_navigator.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/navigation/obstacle_memory.h"
#include "algorithms/navigation/potential.h"
#include "algorithms/navigation/reactive_navigator.h"
#include "tests/support/circle_scan.h"

namespace toponav::algorithms {
namespace {

using testing::Circle;
using testing::ScanCircles;

TEST(AstarDwaTest, TargetOrientationHeuristicMatchesEquationA1) {
  const Pose2d g{2.0, 0.0, 0.0};
  // From behind the goal along its heading: the bias term vanishes.
  EXPECT_NEAR(TargetOrientationHeuristic(0.0, 0.0, g, 0.5, 0.05), 2.0, 1e-12);
  // From the front: |d| + tau_b / |d| * 2.
  EXPECT_NEAR(TargetOrientationHeuristic(4.0, 0.0, g, 0.5, 0.05), 2.0 + 0.5 / 2.0 * 2.0, 1e-12);
  EXPECT_NEAR(TargetOrientationHeuristic(2.0, 1.0, g, 0.5, 0.05), 1.0 + 0.5, 1e-12);
}

// A wall at x = 1.5 from y = -1 to 1, across the way from the origin to (3, 0).
std::vector<Circle> WallAhead() {
  std::vector<Circle> wall;
  for (int i = -10; i <= 10; ++i) wall.push_back({1.5, 0.1 * i, 0.06});
  return wall;
}

// What the lasers see of `wall` from `robot`, handed to the navigator.
void SeeWall(AstarDwaNavigator* nav, const std::vector<Circle>& wall, const Pose2d& robot,
             int64_t now_ns) {
  std::vector<float> xs, ys;
  ScanCircles(robot, wall, &xs, &ys);
  nav->OnScan(robot, xs, ys, now_ns);
}

// The robot after one 0.04 s control cycle at (v, w).
Pose2d Drive(const Pose2d& robot, double v, double w) {
  return {robot.x_m + v * std::cos(robot.yaw_rad) * 0.04,
          robot.y_m + v * std::sin(robot.yaw_rad) * 0.04, WrapAngle(robot.yaw_rad + w * 0.04)};
}

TEST(AstarDwaTest, PlansAroundAWallAndDrivesToTheGoal) {
  AstarDwaParams p;
  p.defer_plan = false;  // plans in Step
  p.costmap.size_m = 8.0;
  AstarDwaNavigator nav(p, {0.0, 0.0, 0.0});
  const std::vector<Circle> wall = WallAhead();
  Pose2d robot{0.0, 0.0, 0.0};
  SeeWall(&nav, wall, robot, 0);
  nav.SetGoal({3.0, 0.0, 0.0});
  ASSERT_TRUE(nav.Plan(robot));
  double max_abs_y = 0.0;
  for (const Pose2d& q : nav.path()) max_abs_y = std::max(max_abs_y, std::abs(q.y_m));
  EXPECT_GT(max_abs_y, 1.0);  // the path goes round the wall's end
  double v = 0.0, w = 0.0;
  bool arrived = false;
  for (int i = 0; i < 3000 && !arrived; ++i) {
    const int64_t now = static_cast<int64_t>(i * 0.04e9);
    if (i % 2 == 0) {
      SeeWall(&nav, wall, robot, now);
    }
    const NavCommand c = nav.Step(robot, v, w, now);
    arrived = c.state == NavState::kArrived;
    v = c.v_mps, w = c.omega_radps;
    robot = Drive(robot, v, w);
    for (const Circle& c2 : wall) {
      ASSERT_GT(std::hypot(robot.x_m - c2.x, robot.y_m - c2.y) - c2.r, p.robot_radius_m - 0.03);
    }
  }
  EXPECT_TRUE(arrived);
}

// Deferred planning (the drive task's worker): Step asks instead of planning and stands still,
// not blocked, until a plan comes; a plan made on a copy of the costmap with CostmapAstar is the
// inline plan, point for point; a plan for a goal since replaced is dropped; a failed plan is a
// blockage. The run then drives round the wall as the inline one does.
TEST(AstarDwaTest, DeferredPlansComeFromACopyOfTheCostmapAndStaleOnesAreDropped) {
  AstarDwaParams p;
  p.defer_plan = false;  // plans in Step
  p.costmap.size_m = 8.0;
  AstarDwaParams deferred = p;
  deferred.defer_plan = true;
  AstarDwaNavigator inline_nav(p, {0.0, 0.0, 0.0});
  AstarDwaNavigator nav(deferred, {0.0, 0.0, 0.0});
  const std::vector<Circle> wall = WallAhead();
  Pose2d robot{0.0, 0.0, 0.0};
  SeeWall(&inline_nav, wall, robot, 0);
  SeeWall(&nav, wall, robot, 0);
  const Pose2d goal{3.0, 0.0, 0.0};
  inline_nav.SetGoal(goal);
  nav.SetGoal(goal);
  ASSERT_TRUE(inline_nav.Plan(robot));

  NavCommand c = nav.Step(robot, 0.0, 0.0, 0);
  EXPECT_EQ(c.state, NavState::kDriving);  // waiting for its first plan: no blockage
  EXPECT_EQ(c.v_mps, 0.0);
  AstarDwaNavigator::PlanRequest request;
  ASSERT_TRUE(nav.TakePlanRequest(&request));
  EXPECT_FALSE(nav.TakePlanRequest(&request));  // one at a time
  LocalCostmap copy = nav.costmap();
  const size_t cells = static_cast<size_t>(copy.size()) * static_cast<size_t>(copy.size());
  CostmapAstar worker(cells);
  ASSERT_TRUE(worker.Plan(copy, request.start, request.target, nav.Cost()));
  ASSERT_EQ(worker.path().size(), inline_nav.path().size());
  for (size_t i = 0; i < worker.path().size(); ++i) {
    EXPECT_EQ(worker.path()[i].x_m, inline_nav.path()[i].x_m);
    EXPECT_EQ(worker.path()[i].y_m, inline_nav.path()[i].y_m);
  }
  // A plan for the goal before a new one is dropped.
  nav.SetGoal(goal);
  nav.AdoptPlan(request, true, worker.path());
  EXPECT_TRUE(nav.path().empty());
  c = nav.Step(robot, 0.0, 0.0, 40'000'000);
  ASSERT_TRUE(nav.TakePlanRequest(&request));
  // A failed plan is a blockage.
  nav.AdoptPlan(request, false, {});
  c = nav.Step(robot, 0.0, 0.0, 80'000'000);
  EXPECT_EQ(c.state, NavState::kBlocked);
  ASSERT_TRUE(nav.TakePlanRequest(&request));
  ASSERT_TRUE(worker.Plan(nav.costmap(), request.start, request.target, nav.Cost()));
  nav.AdoptPlan(request, true, worker.path());
  EXPECT_EQ(nav.path().size(), inline_nav.path().size());
  // Driven with the plans handed back a step after they were asked for, it arrives.
  double v = 0.0, w = 0.0;
  bool arrived = false, pending = false;
  for (int i = 3; i < 3000 && !arrived; ++i) {
    const int64_t now = static_cast<int64_t>(i * 0.04e9);
    if (pending) {
      const bool found = worker.Plan(copy, request.start, request.target, nav.Cost());
      nav.AdoptPlan(request, found, worker.path());
      pending = false;
    }
    if (i % 2 == 0) {
      SeeWall(&nav, wall, robot, now);
    }
    c = nav.Step(robot, v, w, now);
    arrived = c.state == NavState::kArrived;
    if (nav.TakePlanRequest(&request)) {
      copy = nav.costmap();
      pending = true;
    }
    v = c.v_mps, w = c.omega_radps;
    robot = Drive(robot, v, w);
  }
  EXPECT_TRUE(arrived);
  EXPECT_LT(std::hypot(robot.x_m - goal.x_m, robot.y_m - goal.y_m), 0.15);
}

TEST(AstarDwaTest, WhereTheGovernorWouldHoldItTurnsInPlaceInsteadOfCreeping) {
  // A post 0.05 m ahead of the robot's centre and 0.19 m to its left: outside the round
  // footprint (0.197 m > 0.177 m), inside the governor's band (|y| < 0.207 m, 0.05 m < 0.08 m
  // from the front). The goal is 3 m ahead. Without the post DWA drives forward; with it, it
  // asks for no forward speed and turns away from the post (right), where the band is clear.
  for (const bool post : {false, true}) {
    AstarDwaParams p;
    p.defer_plan = false;  // plans in Step
    p.costmap.size_m = 8.0;
    p.respect_governor = true;
    AstarDwaNavigator nav(p, {0.0, 0.0, 0.0});
    const Pose2d robot{0.0, 0.0, 0.0};
    std::vector<float> xs, ys;
    if (post) xs = {0.05f}, ys = {0.19f};
    nav.OnScan(robot, xs, ys, 0);
    nav.SetGoal({3.0, 0.0, 0.0});
    NavCommand c;
    for (int i = 0; i < 3; ++i) c = nav.Step(robot, 0.0, 0.0, static_cast<int64_t>(i * 0.04e9));
    if (!post) {
      EXPECT_GT(c.v_mps, 0.0);
      continue;
    }
    EXPECT_EQ(c.v_mps, 0.0);
    EXPECT_LT(c.omega_radps, 0.0);
  }
}

}  // namespace
}  // namespace toponav::algorithms
