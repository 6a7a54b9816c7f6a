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
#include "algorithms/topomap/route_table.h"
#include "tests/support/alloc_counter.h"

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

// A 7 x 5 grid of nodes 1 m apart with a wall of missing edges, in three places by x: routed
// through the hierarchy's table, every plan is as long as the flat Dijkstra's, and planning
// allocates nothing.
TEST(RoutePlannerTest, ThroughTheHierarchyEveryRouteIsTheFlatOneAndAllocatesNothing) {
  std::vector<Pose2d> nodes;
  std::vector<int32_t> place_of;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      nodes.push_back({1.0 * x, 1.0 * y, 0.0});
      place_of.push_back(x < 2 ? 0 : x < 5 ? 1 : 2);
    }
  }
  std::vector<std::pair<int32_t, int32_t>> edges;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      const int32_t v = y * 7 + x;
      // A wall between x = 3 and x = 4 except at y = 4: the routes detour through the top.
      if (x + 1 < 7 && (x != 3 || y == 4)) edges.push_back({v, v + 1});
      if (y + 1 < 5) edges.push_back({v, v + 7});
    }
  }
  const HierarchicalRouteTable table(nodes, edges, place_of);
  ASSERT_TRUE(table.ok()) << table.why();
  EXPECT_EQ(table.places(), 3);
  EXPECT_GE(table.levels(), 1);
  EXPECT_NEAR(table.Cost(0, 6), 14.0, 1e-5);  // up 4, across 6, down 4
  RoutePlanner flat(nodes, edges, 1.2);
  RoutePlanner routed(nodes, edges, 1.2);
  routed.SetRouteTable(&table);
  std::array<Pose2d, 64> a{}, b{};
  const std::vector<std::pair<Pose2d, Pose2d>> trips = {{{0.1, 0.2, 0}, {6.2, 0.1, 1.0}},
                                                        {{3.0, 0.4, 0}, {4.0, 0.4, 0}},
                                                        {{5.5, 3.3, 0}, {0.2, 1.7, 0}},
                                                        {{2.0, 2.0, 0}, {2.6, 2.1, 0}}};
  const auto length = [&](const RoutePlanner& p, const Pose2d& from, const Pose2d& to) {
    double len = 0.0;
    Pose2d at = from;
    for (int32_t v : p.last_path()) {
      len += std::hypot(nodes[static_cast<size_t>(v)].x_m - at.x_m,
                        nodes[static_cast<size_t>(v)].y_m - at.y_m);
      at = nodes[static_cast<size_t>(v)];
    }
    return len + std::hypot(to.x_m - at.x_m, to.y_m - at.y_m);
  };
  for (const auto& [from, to] : trips) {
    const size_t nf = flat.Plan(from, to, 1.0, a);
    size_t nr = 0;
    {
      testing::ScopedAllocationCount count;
      nr = routed.Plan(from, to, 1.0, b);
      EXPECT_EQ(count.count(), 0);
    }
    ASSERT_GT(nf, 0u);
    ASSERT_GT(nr, 0u);
    EXPECT_NEAR(length(routed, from, to), length(flat, from, to), 1e-9);
    EXPECT_EQ(b[nr - 1].x_m, to.x_m);
  }
  EXPECT_EQ(routed.hierarchy_stats().routes, 4);
  EXPECT_LE(routed.hierarchy_stats().gap_max, 1e-9);
  EXPECT_EQ(flat.hierarchy_stats().routes, 0);

  place_of[3] = -1;
  const HierarchicalRouteTable none(nodes, edges, place_of);
  EXPECT_FALSE(none.ok());
  EXPECT_STREQ(none.why(), "a node without a place");
}

}  // namespace
}  // namespace toponav::algorithms
