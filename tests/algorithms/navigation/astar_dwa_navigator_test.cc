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

TEST(AstarDwaTest, PlansAroundAWallAndDrivesToTheGoal) {
  AstarDwaParams p;
  p.costmap.size_m = 8.0;
  AstarDwaNavigator nav(p, {0.0, 0.0, 0.0});
  // A wall at x = 1.5 from y = -1 to 1 seen from the start.
  std::vector<Circle> wall;
  for (int i = -10; i <= 10; ++i) wall.push_back({1.5, 0.1 * i, 0.06});
  Pose2d robot{0.0, 0.0, 0.0};
  std::vector<float> xs, ys;
  ScanCircles(robot, wall, &xs, &ys);
  nav.OnScan(robot, xs, ys, 0);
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
      ScanCircles(robot, wall, &xs, &ys);
      nav.OnScan(robot, xs, ys, now);
    }
    const NavCommand c = nav.Step(robot, v, w, now);
    arrived = c.state == NavState::kArrived;
    v = c.v_mps, w = c.omega_radps;
    robot = {robot.x_m + v * std::cos(robot.yaw_rad) * 0.04,
             robot.y_m + v * std::sin(robot.yaw_rad) * 0.04, WrapAngle(robot.yaw_rad + w * 0.04)};
    for (const Circle& c2 : wall) {
      ASSERT_GT(std::hypot(robot.x_m - c2.x, robot.y_m - c2.y) - c2.r, p.robot_radius_m - 0.03);
    }
  }
  EXPECT_TRUE(arrived);
}

TEST(AstarDwaTest, WhereTheGovernorWouldHoldItTurnsInPlaceInsteadOfCreeping) {
  // A post 0.05 m ahead of the robot's centre and 0.19 m to its left: outside the round
  // footprint (0.197 m > 0.177 m), inside the governor's band (|y| < 0.207 m, 0.05 m < 0.08 m
  // from the front). The goal is 3 m ahead. Without the post DWA drives forward; with it, it
  // asks for no forward speed and turns away from the post (right), where the band is clear.
  for (const bool post : {false, true}) {
    AstarDwaParams p;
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
