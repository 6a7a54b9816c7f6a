// The explored map's laser pose correction.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/explored_map.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "tests/support/explore_worlds.h"

namespace toponav::algorithms {
namespace {

using namespace explore_test;  // NOLINT(google-build-using-namespace): the tests' worlds

TEST(ExploredMapTest, LaserPoseCorrectionRemovesOdometryError) {
  const OccupancyGrid world = TwoRooms();
  ExploredMap map(ExploredMapParams{});
  std::vector<float> xs, ys;
  const Pose2d a{1.5, 2.0, 0.0}, b{3.0, 1.4, 0.4};
  Scan(world, a, &xs, &ys);
  ASSERT_EQ(map.Add(a, xs, ys, -1, 0), 0);
  // Odometry says b, off by 0.12 m and 0.04 rad from where the robot really is.
  const Pose2d truth{3.1, 1.33, 0.44};
  Scan(world, truth, &xs, &ys);
  ASSERT_EQ(map.Add(b, xs, ys, 0, 1), 1);
  const ExploredNode& n = map.nodes()[1];
  EXPECT_TRUE(n.matched);
  EXPECT_NEAR(n.pose.x_m, truth.x_m, 0.02);
  EXPECT_NEAR(n.pose.y_m, truth.y_m, 0.02);
  EXPECT_NEAR(n.pose.yaw_rad, truth.yaw_rad, 0.01);
  ASSERT_EQ(map.edges().size(), 1u);
  EXPECT_NEAR(map.edges()[0].cost_m, std::hypot(truth.x_m - a.x_m, truth.y_m - a.y_m), 0.02);
}

}  // namespace
}  // namespace toponav::algorithms
