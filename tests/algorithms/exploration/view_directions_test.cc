// Unexplored view directions (eqs. 3.2-3.6).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/exploration/view_directions.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "tests/support/explore_worlds.h"

namespace toponav::algorithms {
namespace {

using namespace explore_test;  // NOLINT(google-build-using-namespace): the tests' worlds

TEST(ViewDirectionsTest, ObstructedWhereTheDepthJumpsMoreThanTheRobotsWidth) {
  LaserBubble b;
  for (int i = 0; i < 360; ++i) Add(&b, i < 90 ? 1.0 : 3.0, (i + 0.5) * kDeg);
  ViewParams p;
  p.robot_radius_m = 0.18;
  std::vector<ViewDirection> out;
  out.reserve(64);
  const Pose2d base{0.0, 0.0, 0.0};
  ASSERT_EQ(ExtractViews(b, base, 4, p, &out), 2u);  // at 90 and at 0/360 degrees
  const ViewDirection& v = out[0].bearing_rad > 1.0 ? out[0] : out[1];
  EXPECT_EQ(v.kind, ViewKind::kObstructed);
  EXPECT_EQ(v.base, 4u);
  EXPECT_NEAR(v.bearing_rad, 90 * kDeg, 1e-9);
  EXPECT_EQ(v.far_side, 1);  // counter-clockwise of 90 degrees is the 3 m side
  // Eq. 3.6: the centre is at the mean of both depths along the direction; eq. 3.11: psi.
  EXPECT_NEAR(v.cx_m, 0.0, 1e-9);
  EXPECT_NEAR(v.cy_m, 2.0, 1e-9);
  EXPECT_NEAR(v.extent_m, 2.0, 1e-9);
  // A jump narrower than 2 rho_r is no passage.
  p.robot_radius_m = 1.1;
  out.clear();
  EXPECT_EQ(ExtractViews(b, base, 0, p, &out), 0u);
}

TEST(ViewDirectionsTest, OpenRunsAreCutIntoSegmentsNoWiderThanTauD) {
  LaserBubble b;
  for (int i = 0; i < 360; ++i) {
    if (i < 90 || i >= 180) Add(&b, 1.0, (i + 0.5) * kDeg);  // open over [90, 180)
  }
  ViewParams p;
  p.tau_d_rad = 45 * kDeg;
  p.robot_radius_m = 5.0;  // no obstructed entries
  std::vector<ViewDirection> out;
  out.reserve(64);
  ASSERT_EQ(ExtractViews(b, {0.0, 0.0, 0.0}, 0, p, &out), 2u);
  EXPECT_NEAR(out[0].bearing_rad, 112.5 * kDeg, 1e-9);
  EXPECT_NEAR(out[1].bearing_rad, 157.5 * kDeg, 1e-9);
  // Eq. 3.11's open case read as the segment's chord at tau_max (errata: one condition).
  EXPECT_NEAR(out[0].extent_m, 2.0 * 5.6 * std::sin(22.5 * kDeg), 1e-9);
  EXPECT_NEAR(std::hypot(out[0].cx_m, out[0].cy_m), 5.6, 1e-9);
}

TEST(ViewDirectionsTest, NeverBeyondTheReservedCapacity) {
  LaserBubble b;
  for (int i = 0; i < 360; ++i) Add(&b, i % 2 == 0 ? 1.0 : 3.0, (i + 0.5) * kDeg);
  std::vector<ViewDirection> out;
  out.reserve(5);
  EXPECT_EQ(ExtractViews(b, {}, 0, ViewParams{}, &out), 5u);
  EXPECT_EQ(out.capacity(), 5u);
}

}  // namespace
}  // namespace toponav::algorithms
