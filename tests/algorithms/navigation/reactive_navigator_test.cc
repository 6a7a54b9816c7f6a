// The reactive navigator in closed loop on a unicycle: free space, around an obstacle, out of
// a V-shaped trap.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/navigation/astar_dwa_navigator.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/navigation/obstacle_memory.h"
#include "algorithms/navigation/potential.h"
#include "algorithms/navigation/reactive_navigator.h"
#include "algorithms/navigation/route_grid.h"
#include "tests/support/circle_scan.h"

namespace toponav::algorithms {
namespace {

using testing::Circle;
using testing::ScanCircles;

// Closed loop: a unicycle with the reactive navigator and a simulated 360 degree laser.
struct LoopResult {
  bool arrived = false;
  double time_s = 0.0;
  double heading_error_rad = 0.0;
  double min_clearance_m = 1e9;
  double path_m = 0.0;
};
LoopResult RunLoop(Pose2d robot, const Pose2d& goal, const std::vector<Circle>& circles,
                   double limit_s, const ReactiveParams& params = ReactiveParams{}) {
  ReactiveNavigator nav(params);
  nav.SetGoal(goal);
  std::vector<float> xs, ys;
  LoopResult out;
  const double dt = 0.04;
  for (int i = 0; i * dt < limit_s; ++i) {
    const int64_t now = static_cast<int64_t>(i * dt * 1e9);
    if (i % 2 == 0) {
      ScanCircles(robot, circles, &xs, &ys);
      nav.OnScan(robot, xs, ys, {}, now);
    }
    const NavCommand c = nav.Step(robot, now);
    if (c.state == NavState::kArrived) {
      out.arrived = true;
      out.time_s = i * dt;
      out.heading_error_rad = std::abs(WrapAngle(robot.yaw_rad - goal.yaw_rad));
      return out;
    }
    const double nx = robot.x_m + c.v_mps * std::cos(robot.yaw_rad) * dt;
    const double ny = robot.y_m + c.v_mps * std::sin(robot.yaw_rad) * dt;
    out.path_m += std::hypot(nx - robot.x_m, ny - robot.y_m);
    robot = {nx, ny, WrapAngle(robot.yaw_rad + c.omega_radps * dt)};
    for (const Circle& k : circles) {
      out.min_clearance_m =
          std::min(out.min_clearance_m, std::hypot(robot.x_m - k.x, robot.y_m - k.y) - k.r);
    }
  }
  return out;
}

TEST(ReactiveNavigatorTest, ReachesGoalPosesInFreeSpaceWithTheirHeadings) {
  const std::vector<Circle> far = {{20.0, 20.0, 0.5}};
  for (const Pose2d goal :
       {Pose2d{2.0, 0.0, 0.0}, Pose2d{1.0, 1.0, M_PI / 2}, Pose2d{0.0, 1.5, 0.0},
        Pose2d{-1.0, 0.5, 0.0}, Pose2d{0.5, 0.0, M_PI}}) {
    const LoopResult r = RunLoop({0.0, 0.0, 0.0}, goal, far, 60.0);
    EXPECT_TRUE(r.arrived) << goal.x_m << "," << goal.y_m << "," << goal.yaw_rad;
    EXPECT_LT(r.heading_error_rad, 0.03 + 1e-9);
    const double straight = std::hypot(goal.x_m, goal.y_m);
    EXPECT_LT(r.path_m, 2.0 * straight + 1.0) << goal.x_m << "," << goal.y_m;
  }
}

TEST(ReactiveNavigatorTest, GoesAroundAnObstacleWithoutTouchingIt) {
  const std::vector<Circle> post = {{1.5, 0.0, 0.3}};
  const LoopResult r = RunLoop({0.0, 0.0, 0.0}, {3.0, 0.0, 0.0}, post, 60.0);
  ASSERT_TRUE(r.arrived);
  EXPECT_GT(r.min_clearance_m, ReactiveParams{}.potential.robot_radius_m);
}

TEST(ReactiveNavigatorTest, GetsOutOfAVShapedTrap) {
  // A V of posts opening towards the robot, the goal behind it (figure 2.6(c)).
  std::vector<Circle> v;
  for (int i = 0; i <= 10; ++i) {
    v.push_back({1.5 + 0.1 * i, 0.1 * i, 0.06});
    v.push_back({1.5 + 0.1 * i, -0.1 * i, 0.06});
  }
  const LoopResult r = RunLoop({0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, v, 120.0);
  ASSERT_TRUE(r.arrived);
  EXPECT_GT(r.min_clearance_m, ReactiveParams{}.potential.robot_radius_m);
}

TEST(ReactiveNavigatorTest, FollowsTheGuidesRouteOutOfADeepCupAndUsesIt) {
  // A cup 3 m deep and 3 m wide opening towards the robot, the goal behind its bottom: the
  // route over what the lasers have mapped leads round it.
  std::vector<Circle> cup;
  for (double t = 0.0; t <= 3.0 + 1e-9; t += 0.1) {
    cup.push_back({1.0 + t, 1.5, 0.06});
    cup.push_back({1.0 + t, -1.5, 0.06});
    cup.push_back({4.0, -1.5 + t, 0.06});
  }
  const Pose2d goal{6.0, 0.0, 0.0};
  ReactiveNavigator nav(ReactiveParams{});
  nav.SetGoal(goal);
  RouteGridParams gp;
  gp.size_m = 20.0;
  RouteGrid grid(gp, 0.0, 0.0);
  Pose2d robot{0.0, 0.0, 0.0};
  std::vector<float> xs, ys;
  const double dt = 0.04;
  bool arrived = false, guided = false;
  double clearance = 1e9, path_m = 0.0;
  for (int i = 0; i * dt < 150.0 && !arrived; ++i) {
    const int64_t now = static_cast<int64_t>(i * dt * 1e9);
    if (i % 2 == 0) {
      ScanCircles(robot, cup, &xs, &ys);
      nav.OnScan(robot, xs, ys, {}, now);
      grid.AddScan(robot, xs, ys);
    }
    if (i % 25 == 0) {  // a route every second, as the guide task gives one
      grid.Search(robot, goal);
      while (grid.Step() == RouteSearch::kSearching) {
      }
      nav.SetGuide(grid.route());
    }
    const NavCommand c = nav.Step(robot, now);
    guided = guided || nav.guided();
    arrived = c.state == NavState::kArrived;
    const double nx = robot.x_m + c.v_mps * std::cos(robot.yaw_rad) * dt;
    const double ny = robot.y_m + c.v_mps * std::sin(robot.yaw_rad) * dt;
    path_m += std::hypot(nx - robot.x_m, ny - robot.y_m);
    robot = {nx, ny, WrapAngle(robot.yaw_rad + c.omega_radps * dt)};
    for (const Circle& k : cup) {
      clearance = std::min(clearance, std::hypot(robot.x_m - k.x, robot.y_m - k.y) - k.r);
    }
  }
  ASSERT_TRUE(arrived);
  EXPECT_TRUE(guided);
  EXPECT_GT(clearance, ReactiveParams{}.potential.robot_radius_m);
  // Round a corner of the cup: about 2 * hypot(3, 1.8) + 2; wandering into the cup costs more.
  EXPECT_LT(path_m, 12.0);
}

}  // namespace
}  // namespace toponav::algorithms
