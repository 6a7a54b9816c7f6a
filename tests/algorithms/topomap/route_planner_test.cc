// Section 5.7: routes over the topological map's nodes, goals every metre with the headings of
// eq. 5.5, and the goal pose last.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <array>
#include <cmath>
#include <vector>

#include "algorithms/topomap/route_planner.h"

namespace toponav::algorithms {
namespace {

// An L of nodes 0.2 m apart: along x from (0, 0) to (4, 0), then up to (4, 3).
std::vector<Pose2d> LNodes() {
  std::vector<Pose2d> n;
  for (int i = 0; i <= 20; ++i) n.push_back({0.2 * i, 0.0, 0.0});
  for (int i = 1; i <= 15; ++i) n.push_back({4.0, 0.2 * i, 0.0});
  return n;
}

TEST(RoutePlannerTest, GoalsFollowTheNodesWithEquation55HeadingsAndEndAtTheGoal) {
  const std::vector<Pose2d> nodes = LNodes();
  RoutePlanner planner(nodes, 0.3);
  std::array<Pose2d, 64> out;
  const Pose2d goal{4.0, 3.0, 2.0};
  const size_t n = planner.Plan({0.05, 0.02, 0.0}, goal, 1.0, out);
  ASSERT_GE(n, 5u);
  ASSERT_LE(n, 8u);
  // The last goal is g* with its own heading.
  EXPECT_DOUBLE_EQ(out[n - 1].x_m, goal.x_m);
  EXPECT_DOUBLE_EQ(out[n - 1].yaw_rad, 2.0);
  for (size_t i = 0; i + 1 < n; ++i) {
    // Every goal is on the L; on the first leg it faces +x, on the second +y (eq. 5.5: towards
    // the next node). The corner node faces up the second leg.
    const bool first_leg = out[i].y_m < 1e-9 && out[i].x_m < 4.0 - 1e-9;
    EXPECT_NEAR(out[i].yaw_rad, first_leg ? 0.0 : M_PI / 2, 1e-9) << i;
    if (i > 0) {
      EXPECT_GT(std::hypot(out[i].x_m - out[i - 1].x_m, out[i].y_m - out[i - 1].y_m), 0.9);
    }
  }
  // Every node but the corner, which the 0.28 m diagonal edge cuts.
  EXPECT_EQ(planner.last_path().size(), nodes.size() - 1);
}

TEST(RoutePlannerTest, NoRouteWhenCutOrFarFromTheMap) {
  std::vector<Pose2d> nodes = LNodes();
  nodes.erase(nodes.begin() + 10);  // a 0.4 m gap: the graph is cut
  RoutePlanner cut(nodes, 0.3);
  std::array<Pose2d, 64> out;
  EXPECT_EQ(cut.Plan({0.0, 0.0, 0.0}, {4.0, 3.0, 0.0}, 1.0, out), 0u);
  RoutePlanner whole(LNodes(), 0.3);
  EXPECT_EQ(whole.Plan({0.0, 0.0, 0.0}, {10.0, 10.0, 0.0}, 1.0, out), 0u);  // goal off the map
  EXPECT_EQ(whole.Plan({0.0, 0.0, 0.0}, {4.0, 3.0, 0.0}, 1.0, std::span<Pose2d>{}), 0u);
}

// An explored map: nodes metres apart joined by the edges the robot drove. The goal is as near
// to node 2 as to node 1, at the end of a long branch; the route ends at node 1, shorter in all.
// When the check refuses node 1's leg to the goal (a wall between them), it goes round by node 2.
TEST(RoutePlannerTest, OnEdgesTheRouteAttachesWhereTheWholeWayIsShortestAndClear) {
  const std::vector<Pose2d> nodes = {{0, 0, 0}, {3, 0, 0}, {3, 6, 0}, {6, 6, 0}};
  const std::vector<std::pair<int32_t, int32_t>> edges = {{0, 1}, {1, 2}, {2, 3}};
  RoutePlanner planner(nodes, edges, 4.0);
  std::array<Pose2d, 64> out{};
  const Pose2d goal{5.0, 3.0, 1.0};
  size_t n = planner.Plan({-2.0, 0.0, 0.0}, goal, 1.0, out);
  ASSERT_GT(n, 2u);
  const auto path = planner.last_path();
  EXPECT_EQ(std::vector<int32_t>(path.begin(), path.end()), (std::vector<int32_t>{0, 1}));
  EXPECT_EQ(out[n - 1].x_m, goal.x_m);
  EXPECT_EQ(out[n - 1].yaw_rad, 1.0);
  for (size_t i = 0; i + 1 < n; ++i) {  // every goal on a leg, at most 1 m apart
    const double step =
        i == 0 ? 0.0 : std::hypot(out[i].x_m - out[i - 1].x_m, out[i].y_m - out[i - 1].y_m);
    EXPECT_LE(step, 1.0 + 1e-9) << i;
  }
  planner.SetLegCheck([](int32_t node, double, double y_m) { return node != 1 || y_m < 1.0; });
  n = planner.Plan({-2.0, 0.0, 0.0}, goal, 1.0, out);
  const auto round = planner.last_path();
  EXPECT_EQ(std::vector<int32_t>(round.begin(), round.end()), (std::vector<int32_t>{0, 1, 2}));
  EXPECT_EQ(out[n - 1].x_m, goal.x_m);
}

}  // namespace
}  // namespace toponav::algorithms
