// Chapter 2: covering disks, obstacle memory, the potential (with the errata fixes), the reactive
// controller in closed loop on a unicycle, and the A* + DWA baseline.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/navigation/astar_dwa_navigator.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/navigation/obstacle_memory.h"
#include "algorithms/navigation/potential.h"
#include "algorithms/navigation/reactive_navigator.h"

namespace toponav::algorithms {
namespace {

// A 360-degree scan (base_link) of circles in the world, from `robot`.
struct Circle {
  double x, y, r;
};
void ScanCircles(const Pose2d& robot, const std::vector<Circle>& circles, std::vector<float>* xs,
                 std::vector<float>* ys) {
  xs->clear();
  ys->clear();
  for (int i = 0; i < 720; ++i) {
    const double a = robot.yaw_rad + i * M_PI / 360.0;
    const double ux = std::cos(a), uy = std::sin(a);
    double best = 5.6;
    for (const Circle& c : circles) {
      const double ox = robot.x_m - c.x, oy = robot.y_m - c.y;
      const double b = ox * ux + oy * uy;
      const double disc = b * b - (ox * ox + oy * oy - c.r * c.r);
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0.02 && t < best) best = t;
    }
    if (best >= 5.6) continue;
    const double lx = best * std::cos(i * M_PI / 360.0), ly = best * std::sin(i * M_PI / 360.0);
    xs->push_back(static_cast<float>(lx));
    ys->push_back(static_cast<float>(ly));
  }
}

TEST(CoveringDisksTest, EveryPointIsCoveredAndNoDiskIsTooLarge) {
  // A straight wall 1 m ahead from y = -1 to 1 and a post to the left.
  std::vector<float> xs, ys;
  for (int i = 0; i <= 100; ++i) {
    xs.push_back(1.0f);
    ys.push_back(-1.0f + 0.02f * static_cast<float>(i));
  }
  for (int i = 0; i < 5; ++i) {
    xs.push_back(0.01f * static_cast<float>(i));
    ys.push_back(2.0f);
  }
  const CoveringParams p{0.05, 0.2, 0.025};
  std::vector<Disk> disks(256);
  const size_t n = CoverWithDisks(xs, ys, {}, p, 7, disks);
  ASSERT_GT(n, 4u);
  for (size_t k = 0; k < n; ++k) EXPECT_LE(disks[k].r_m, p.rho_max_m + 1e-9);
  for (size_t i = 0; i < xs.size(); ++i) {
    bool covered = false;
    for (size_t k = 0; k < n; ++k) {
      covered |= std::hypot(xs[i] - disks[k].x_m, ys[i] - disks[k].y_m) <= disks[k].r_m + 1e-6;
    }
    EXPECT_TRUE(covered) << "point " << i;
  }
  // The 4 cm post is shorter than 2 rho_max: one disk; the 2 m wall needs 2 m / (2 rho_max).
  EXPECT_NEAR(disks[n - 1].x_m, 0.02, 1e-6);
  EXPECT_GE(n - 1, 5u);
  EXPECT_LE(n - 1, 7u);
  EXPECT_EQ(disks[0].stamp_ns, 7);
}

TEST(CoveringDisksTest, RelativeRangeJumpSplitsSegments) {
  // Two points 1 cm apart laterally but at ranges 1.0 and 1.2: |1 - 1.2| / 2.2 = 0.09 > 0.05.
  const std::vector<float> xs = {1.0f, 1.2f}, ys = {0.0f, 0.01f};
  std::vector<Disk> disks(8);
  EXPECT_EQ(CoverWithDisks(xs, ys, {}, CoveringParams{0.05, 0.2, 0.025}, 0, disks), 2u);
  EXPECT_EQ(CoverWithDisks(xs, ys, {}, CoveringParams{0.10, 0.2, 0.025}, 0, disks), 1u);
  // A laser boundary splits too.
  const size_t breaks[1] = {1};
  EXPECT_EQ(CoverWithDisks(xs, ys, breaks, CoveringParams{0.10, 0.2, 0.025}, 0, disks), 2u);
}

TEST(PotentialTest, GradientBearingMatchesNumericalGradient) {
  const Pose2d w{2.0, 1.0, 0.7};
  const std::vector<Disk> obstacles = {{1.0, 0.3, 0.15, 0}, {1.5, 1.8, 0.2, 0}};
  const PotentialParams p;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0.0, 0.0}, {0.3, 1.2}, {2.8, 0.2}, {1.0, -0.6}, {3.0, 2.5}}) {
    const double h = 1e-6;
    const double gx =
        (LogPhiHat(x + h, y, w, obstacles, p) - LogPhiHat(x - h, y, w, obstacles, p)) / (2 * h);
    const double gy =
        (LogPhiHat(x, y + h, w, obstacles, p) - LogPhiHat(x, y - h, w, obstacles, p)) / (2 * h);
    const GradientResult g = NegativeGradientBearing(x, y, w, obstacles, p);
    EXPECT_FALSE(g.blocked);
    EXPECT_NEAR(WrapAngle(g.bearing_rad - std::atan2(-gy, -gx)), 0.0, 1e-5) << x << "," << y;
  }
}

TEST(PotentialTest, HeadingTermIsNonNegativeAndPrefersApproachAlongTheHeading) {
  // Errata eq. 2.4: the heading term must not go negative. Coming from behind the goal (along its
  // heading) is cheaper than from the side, which is cheaper than from the front.
  const Pose2d w{0.0, 0.0, 0.0};
  const PotentialParams p;
  const double behind = LogPhiHat(-1.0, 0.0, w, {}, p);
  const double side = LogPhiHat(0.0, 1.0, w, {}, p);
  const double front = LogPhiHat(1.0, 0.0, w, {}, p);
  EXPECT_LT(behind, side);
  EXPECT_LT(side, front);
  EXPECT_NEAR(behind, p.k * std::log(1.0 * p.eta1), 1e-12);  // h = 0
  // Errata eq. 2.5: a thousand obstacles neither overflow nor underflow the product.
  std::vector<Disk> many;
  for (int i = 0; i < 1000; ++i) many.push_back({5.0 + 0.01 * i, 3.0, 0.1, 0});
  EXPECT_TRUE(std::isfinite(LogPhiHat(-1.0, 0.0, w, many, p)));
  // Inside an obstacle's inflated disk: blocked, and the way out points away from it.
  const std::vector<Disk> one = {{0.5, 0.0, 0.1, 0}};
  const GradientResult in = NegativeGradientBearing(0.45, 0.01, w, one, p);
  EXPECT_TRUE(in.blocked);
  EXPECT_GT(std::cos(in.bearing_rad - M_PI), 0.9);
}

TEST(PotentialControlTest, NeverReversesAndTurnsHardWhenFacingAway) {
  const ReactiveParams p;
  const NavCommand ahead = PotentialControl(0.0, 0.0, 5.0, p);
  EXPECT_DOUBLE_EQ(ahead.v_mps, p.v_max_mps);
  EXPECT_DOUBLE_EQ(ahead.omega_radps, 0.0);
  const NavCommand behind = PotentialControl(0.0, 3.0, 5.0, p);  // errata eq. 2.6: v >= 0
  EXPECT_DOUBLE_EQ(behind.v_mps, 0.0);
  EXPECT_DOUBLE_EQ(behind.omega_radps, p.omega_max_radps);
  EXPECT_NEAR(PotentialControl(0.0, 0.0, 0.25, p).v_mps, p.v_max_mps * 0.25 / p.slow_radius_m,
              1e-12);
}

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

TEST(ObstacleMemoryTest, RemembersOccludedDisksAndForgetsOnesSeenThrough) {
  ObstacleMemory memory(64, 9.0);
  PolarScan polar;
  // Scan 1: a disk 1 m ahead.
  const Disk seen{1.0, 0.0, 0.1, 0};
  std::vector<float> xs = {0.9f}, ys = {0.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {&seen, 1}, polar, 0);
  ASSERT_EQ(memory.size(), 1u);
  // Scan 2 from the same pose sees nothing in that direction (no return): kept (unknown).
  xs = {0.0f};
  ys = {-2.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 1'000'000'000);
  EXPECT_EQ(memory.size(), 1u);
  // Scan 3 sees a wall 3 m ahead through where the disk was: forgotten.
  xs = {3.0f};
  ys = {0.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 2'000'000'000);
  EXPECT_EQ(memory.size(), 0u);
  // Too old: forgotten after the horizon even when occluded.
  memory.Update({0.0, 0.0, 0.0}, {&seen, 1}, polar, 3'000'000'000);
  xs = {0.3f};
  ys = {0.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 5'000'000'000);
  EXPECT_EQ(memory.size(), 1u);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 13'000'000'000);
  EXPECT_EQ(memory.size(), 0u);
}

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

}  // namespace
}  // namespace toponav::algorithms
