// Local decisions (section 3.5, eq. 3.11) with the errata's reading of the overlap test.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/exploration/local_decisions.h"
#include "algorithms/exploration/view_directions.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "tests/support/explore_worlds.h"

namespace toponav::algorithms {
namespace {

using namespace explore_test;  // NOLINT(google-build-using-namespace): the tests' worlds

TEST(LocalDecisionsTest, OverlapReadingOfTheErrataExcludesWayBackToEarlierBasePoints) {
  // Open all around: one open entry per 45 degrees. An earlier base point 4 m behind (west)
  // makes the directions towards it explored: c_k + n tau_s u lies within n tau_p of it.
  LaserBubble b;
  ViewParams vp;
  std::vector<ViewDirection> u;
  u.reserve(64);
  const Pose2d x{0.0, 0.0, 0.0};
  ExtractViews(b, x, 1, vp, &u);
  ASSERT_EQ(u.size(), 8u);
  LocalParams lp;
  lp.tau_s_m = 2.0;
  lp.tau_p_m = 1.8;
  lp.min_utility_m = 0.0;
  LocalDecider decider(BubbleParams{}, lp);
  std::vector<MoveDirection> dirs;
  dirs.reserve(64);
  const std::vector<Pose2d> bases{{-4.0, 0.0, 0.0}, x};
  decider.Decide(b, x, 1, u, bases, {}, &dirs);
  ASSERT_FALSE(dirs.empty());
  for (const MoveDirection& d : dirs) {
    // West (within about 25 degrees of pi) is explored; every other direction survives.
    EXPECT_GT(std::abs(WrapAngle(d.bearing_rad - M_PI)), 25 * kDeg) << d.bearing_rad;
  }
  bool east = false;
  for (const MoveDirection& d : dirs) east |= std::abs(d.bearing_rad) < 30 * kDeg;
  EXPECT_TRUE(east);
  // The kappa surface says the same: the bin due west is 0, due east 1.
  EXPECT_EQ(decider.kappa()[b.BinOf(M_PI)], 0);
  EXPECT_EQ(decider.kappa()[b.BinOf(0.0)], 1);
}

TEST(LocalDecisionsTest, ObstructedDirectionGivesMovesTowardsItsFarSideOnly) {
  // A wall 1 m away over [0, 90) degrees, open beyond: the gap at 90 degrees (far side
  // counter-clockwise) gives directions in [90 + eps-, 90 + eps+].
  LaserBubble b;
  for (int i = 0; i < 360; ++i) {
    if (i < 90) Add(&b, 1.0, (i + 0.5) * kDeg);
    if (i >= 180) Add(&b, 1.0, (i + 0.5) * kDeg);
  }
  ViewParams vp;
  std::vector<ViewDirection> u;
  u.reserve(64);
  ExtractViews(b, {}, 0, vp, &u);
  std::vector<ViewDirection> obstructed;
  obstructed.reserve(8);
  for (const ViewDirection& e : u) {
    if (e.kind == ViewKind::kObstructed && std::abs(e.bearing_rad - M_PI / 2) < 0.01) {
      obstructed.push_back(e);
    }
  }
  ASSERT_EQ(obstructed.size(), 1u);
  LocalParams lp;
  lp.eps_minus_rad = 10 * kDeg;
  lp.eps_plus_rad = 60 * kDeg;
  lp.min_utility_m = 0.0;
  LocalDecider decider(BubbleParams{}, lp);
  std::vector<MoveDirection> dirs;
  dirs.reserve(16);
  const std::vector<Pose2d> bases{{}};
  decider.Decide(b, {}, 0, obstructed, bases, {}, &dirs);
  for (int i = 0; i < 360; ++i) {
    const bool inside = i >= 100 && i <= 150;
    if (!inside) {
      EXPECT_EQ(decider.kappa()[static_cast<size_t>(i)], 0) << i;
    }
  }
  ASSERT_FALSE(dirs.empty());
  EXPECT_GT(dirs[0].bearing_rad, 95 * kDeg);
  EXPECT_LT(dirs[0].bearing_rad, 155 * kDeg);
  EXPECT_GT(dirs[0].utility, 0.0);
}

}  // namespace
}  // namespace toponav::algorithms
