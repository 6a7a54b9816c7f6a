// explore_lite's frontier search and cost (the frontier peer).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/frontier_explorer.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "tests/support/explore_worlds.h"

namespace toponav::algorithms {
namespace {

using namespace explore_test;  // NOLINT(google-build-using-namespace): the tests' worlds

TEST(FrontierExplorerTest, CostIsExploreLitesWithTheCellSizeTwiceOnTheDistance) {
  FrontierParams p;
  p.grid_side_m = 20.0;
  FrontierExplorer fe(p, {});
  // One scan in a corridor along x: walls at y = +-1, open ahead and behind.
  std::vector<float> xs, ys;
  for (double x = -3.0; x <= 3.0; x += 0.05) {
    xs.push_back(static_cast<float>(x));
    ys.push_back(1.0f);
    xs.push_back(static_cast<float>(x));
    ys.push_back(-1.0f);
  }
  ExploreInput in;
  in.xs = xs;
  in.ys = ys;
  in.scan_new = true;
  const ExploreOutput out = fe.Step(in);
  ASSERT_TRUE(out.has_goal);
  EXPECT_TRUE(std::isnan(out.goal.yaw_rad));  // any heading
  ASSERT_GE(fe.frontiers().size(), 2u);
  for (const Frontier& f : fe.frontiers()) {
    EXPECT_NEAR(f.cost, 3.0 * f.min_distance_m * 0.1 - 1.0 * f.size * 0.1, 1e-9);
    EXPECT_GE(f.size * 0.1, p.min_frontier_size_m);
  }
  EXPECT_LE(fe.frontiers()[0].cost, fe.frontiers()[1].cost);
  // The goal is the cheapest frontier's centroid.
  EXPECT_DOUBLE_EQ(out.goal.x_m, fe.frontiers()[0].centroid_x_m);
}

TEST(FrontierExplorerTest, EndsWhenNoFrontierIsLeft) {
  FrontierParams p;
  p.grid_side_m = 10.0;
  FrontierExplorer fe(p, {});
  // A closed ring of returns 1 m around the robot: nothing unknown next to free space.
  std::vector<float> xs, ys;
  for (int i = 0; i < 720; ++i) {
    xs.push_back(static_cast<float>(std::cos(i * M_PI / 360.0)));
    ys.push_back(static_cast<float>(std::sin(i * M_PI / 360.0)));
  }
  ExploreInput in;
  in.xs = xs;
  in.ys = ys;
  in.scan_new = true;
  fe.Step(in);
  EXPECT_EQ(fe.state(), ExploreState::kFinished);
  EXPECT_EQ(fe.end(), ExploreEnd::kCovered);
}

}  // namespace
}  // namespace toponav::algorithms
