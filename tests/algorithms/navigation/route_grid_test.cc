// The guide's grid and search: a route around a wall it has seen, the same route whether the
// search runs in one step or in many, no route out of a closed ring, a stale obstacle cleared by
// later beams, and a start inside the margin of a wall.
#include "algorithms/navigation/route_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/circle_scan.h"

namespace toponav::algorithms {
namespace {

using testing::Circle;
using testing::ScanCircles;

// A wall of touching posts from (x, y0) to (x, y1).
std::vector<Circle> Wall(double x, double y0, double y1) {
  std::vector<Circle> out;
  for (double y = y0; y <= y1 + 1e-9; y += 0.1) out.push_back({x, y, 0.06});
  return out;
}

// A 20 m window: the default 100 m one takes tens of milliseconds to build.
RouteGridParams Small() {
  RouteGridParams p;
  p.size_m = 20.0;
  return p;
}

void See(RouteGrid* grid, const Pose2d& robot, const std::vector<Circle>& world) {
  std::vector<float> xs, ys;
  ScanCircles(robot, world, &xs, &ys);
  grid->AddScan(robot, xs, ys);
}

RouteSearch Finish(RouteGrid* grid, int* steps = nullptr) {
  int n = 0;
  RouteSearch s = RouteSearch::kSearching;
  while (s == RouteSearch::kSearching && n < 100000) s = grid->Step(), ++n;
  if (steps != nullptr) *steps = n;
  return s;
}

double Length(std::span<const Pose2d> route, const Pose2d& start) {
  double m = 0.0;
  Pose2d at = start;
  for (const Pose2d& p : route) m += std::hypot(p.x_m - at.x_m, p.y_m - at.y_m), at = p;
  return m;
}

// The smallest distance from any route point to any post's surface.
double Clearance(std::span<const Pose2d> route, const std::vector<Circle>& world) {
  double c = 1e9;
  for (const Pose2d& p : route) {
    for (const Circle& k : world) c = std::min(c, std::hypot(p.x_m - k.x, p.y_m - k.y) - k.r);
  }
  return c;
}

TEST(RouteGridTest, RoutesAroundAWallItHasSeenAndEndsAtTheGoal) {
  const std::vector<Circle> wall = Wall(2.0, -2.0, 2.0);
  RouteGrid grid(Small(), 0.0, 0.0);
  const Pose2d start{0.0, 0.0, 0.0}, goal{4.0, 0.0, 0.5};
  See(&grid, start, wall);
  grid.Search(start, goal);
  ASSERT_EQ(Finish(&grid), RouteSearch::kFound);
  const auto route = grid.route();
  ASSERT_GE(route.size(), 2U);
  EXPECT_DOUBLE_EQ(route.back().x_m, goal.x_m);
  EXPECT_DOUBLE_EQ(route.back().yaw_rad, goal.yaw_rad);
  // Around the end of the wall at |y| = 2: at least the two legs to it, and well clear of posts.
  EXPECT_GT(Length(route, start), 2.0 * std::hypot(2.0, 2.0));
  EXPECT_LT(Length(route, start), 2.0 * std::hypot(2.0, 2.6) + 0.8);
  EXPECT_GT(Clearance(route, wall), RouteGridParams{}.block_radius_m - 0.1);
  // Before the wall was seen the route was straight (unknown is free).
  RouteGrid blind(Small(), 0.0, 0.0);
  blind.Search(start, goal);
  ASSERT_EQ(Finish(&blind), RouteSearch::kFound);
  EXPECT_NEAR(Length(blind.route(), start), 4.0, 0.15);
}

TEST(RouteGridTest, ASearchSpreadOverStepsFindsTheSameRoute) {
  const std::vector<Circle> wall = Wall(2.0, -2.0, 2.0);
  RouteGridParams few = Small();
  few.max_expansions = 40;
  RouteGrid sliced(few, 0.0, 0.0), whole(Small(), 0.0, 0.0);
  const Pose2d start{0.0, 0.0, 0.0}, goal{4.0, 0.0, 0.0};
  for (RouteGrid* g : {&sliced, &whole}) {
    See(g, start, wall);
    g->Search(start, goal);
  }
  int steps = 0;
  ASSERT_EQ(Finish(&sliced, &steps), RouteSearch::kFound);
  ASSERT_EQ(Finish(&whole), RouteSearch::kFound);
  EXPECT_GT(steps, 10);
  ASSERT_EQ(sliced.route().size(), whole.route().size());
  for (size_t i = 0; i < whole.route().size(); ++i) {
    EXPECT_EQ(sliced.route()[i].x_m, whole.route()[i].x_m);
    EXPECT_EQ(sliced.route()[i].y_m, whole.route()[i].y_m);
  }
  EXPECT_EQ(sliced.last_expansions(), whole.last_expansions());
}

TEST(RouteGridTest, NoRouteOutOfAClosedRing) {
  std::vector<Circle> ring;
  for (int i = 0; i < 120; ++i) {
    const double a = 2.0 * M_PI * i / 120.0;
    ring.push_back({1.5 * std::cos(a), 1.5 * std::sin(a), 0.06});
  }
  RouteGrid grid(Small(), 0.0, 0.0);
  See(&grid, {0.0, 0.0, 0.0}, ring);
  grid.Search({0.0, 0.0, 0.0}, {5.0, 0.0, 0.0});
  EXPECT_EQ(Finish(&grid), RouteSearch::kUnreachable);
  EXPECT_TRUE(grid.route().empty());
  // A goal outside the window is unreachable at once.
  grid.Search({0.0, 0.0, 0.0}, {50.0, 0.0, 0.0});
  EXPECT_EQ(grid.state(), RouteSearch::kUnreachable);
}

TEST(RouteGridTest, BeamsThroughAGoneObstacleClearIt) {
  const std::vector<Circle> wall = Wall(2.0, -2.0, 2.0);
  RouteGrid grid(Small(), 0.0, 0.0);
  See(&grid, {0.0, 0.0, 0.0}, wall);
  EXPECT_TRUE(grid.Occupied(grid.CellX(1.94), grid.CellY(0.0)) ||
              grid.Occupied(grid.CellX(1.96), grid.CellY(0.05)));
  // The wall is gone; a far wall behind it gives the beams ends.
  const std::vector<Circle> far = Wall(5.0, -3.0, 3.0);
  for (int i = 0; i < 12; ++i) See(&grid, {0.0, 0.0, 0.0}, far);
  for (double y = -0.6; y <= 0.6; y += 0.1) {
    EXPECT_FALSE(grid.Blocked(grid.CellX(2.0), grid.CellY(y))) << y;
  }
  grid.Search({0.0, 0.0, 0.0}, {4.0, 0.0, 0.0});
  ASSERT_EQ(Finish(&grid), RouteSearch::kFound);
  EXPECT_NEAR(Length(grid.route(), {0.0, 0.0, 0.0}), 4.0, 0.15);
}

TEST(RouteGridTest, AStartInsideAWallsMarginStillRoutes) {
  const std::vector<Circle> wall = Wall(0.3, -3.0, 3.0);  // 0.24 m from the robot's centre
  RouteGrid grid(Small(), 0.0, 0.0);
  See(&grid, {0.0, 0.0, 0.0}, wall);
  ASSERT_TRUE(grid.Blocked(grid.CellX(0.0), grid.CellY(0.0)));
  grid.Search({0.0, 0.0, 0.0}, {-3.0, 0.0, 0.0});
  ASSERT_EQ(Finish(&grid), RouteSearch::kFound);
  EXPECT_NEAR(Length(grid.route(), {0.0, 0.0, 0.0}), 3.0, 0.2);
}

}  // namespace
}  // namespace toponav::algorithms
