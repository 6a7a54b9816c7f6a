// The laser bubble (eq. 3.1) and visibility (eq. 3.7).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "tests/support/explore_worlds.h"

namespace toponav::algorithms {
namespace {

using namespace explore_test;  // NOLINT(google-build-using-namespace): the tests' worlds

TEST(LaserBubbleTest, BinsKeepTheNearestReturnAndStartOpen) {
  LaserBubble b;
  EXPECT_TRUE(b.open(0));
  Add(&b, 3.0, 10.5 * kDeg);
  Add(&b, 2.0, 10.2 * kDeg);
  EXPECT_DOUBLE_EQ(b.RangeAlong(10.4 * kDeg), 2.0);
  EXPECT_FALSE(b.open(b.BinOf(10.4 * kDeg)));
  EXPECT_DOUBLE_EQ(b.RangeAlong(-90 * kDeg), b.max_range_m());  // no return: tau_max, open
}

TEST(LaserBubbleTest, VisibilityComparesDepthWithDistance) {
  // Eq. 3.7: visible iff the depth towards c exceeds |c - c_k|.
  LaserBubble b;
  Add(&b, 2.0, 0.5 * kDeg);  // a wall 2 m ahead (bin 0)
  const Pose2d base{1.0, 1.0, 0.0};
  EXPECT_TRUE(Visible(b, base, 2.5, 1.0));   // 1.5 m ahead
  EXPECT_FALSE(Visible(b, base, 3.5, 1.0));  // behind the wall
  EXPECT_TRUE(Visible(b, base, 1.0, 4.0));   // 3 m to the left, open
  const Pose2d turned{1.0, 1.0, M_PI / 2};   // the bubble turns with the base point
  EXPECT_FALSE(Visible(b, turned, 1.0, 3.5));
}

TEST(LaserBubbleTest, OptimisticTransformStartsAtMaxRangeAndKeepsTheMinimum) {
  LaserBubble b, moved;
  Add(&b, 3.0, 0.5 * kDeg);  // a return 3 m ahead
  b.TransformOptimistic({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, &moved);
  EXPECT_NEAR(moved.RangeAlong(0.5 * kDeg), 2.0, 0.03);  // 1 m closer
  EXPECT_TRUE(moved.open(moved.BinOf(M_PI / 2)));        // unknown: optimistic
}

}  // namespace
}  // namespace toponav::algorithms
