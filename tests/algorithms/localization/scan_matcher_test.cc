// Laser pose correction (figures F.5-F.8): disks, then the point-to-line refinement, both the
// allocation-free one and the Ceres one (which must agree).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "algorithms/localization/ceres_refine.h"
#include "algorithms/localization/pose_ekf.h"
#include "algorithms/localization/scan_matcher.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/room_scan.h"

namespace toponav::algorithms {
namespace {

using testing::RoomScan;

struct Pair {
  std::vector<double> rx, ry, cx, cy;
  Pose2d truth;
};
Pair MakePair(const Pose2d& ref, const Pose2d& cur) {
  Pair p;
  RoomScan(ref, &p.rx, &p.ry);
  RoomScan(cur, &p.cx, &p.cy);
  p.truth = Between(ref, cur);
  return p;
}

TEST(ScanMatcherTest, RecoversThePoseFrom30cmAnd03rad) {
  const Pair p = MakePair({0.0, 0.0, 0.0}, {0.5, 0.2, 0.15});
  ScanMatcher m;
  ASSERT_TRUE(m.SetReference(p.rx, p.ry));
  ASSERT_TRUE(m.SetCurrent(p.cx, p.cy));
  const Pose2d guess{p.truth.x_m + 0.3 * std::cos(1.0), p.truth.y_m + 0.3 * std::sin(1.0),
                     p.truth.yaw_rad - 0.3};
  const MatchResult disks = m.MatchDisks(guess);
  ASSERT_TRUE(disks.ok);
  EXPECT_LT(std::hypot(disks.pose.x_m - p.truth.x_m, disks.pose.y_m - p.truth.y_m), 0.15);
  const MatchResult r = m.Refine(disks.pose);
  ASSERT_TRUE(r.ok);
  EXPECT_LT(std::hypot(r.pose.x_m - p.truth.x_m, r.pose.y_m - p.truth.y_m), 0.01);
  EXPECT_LT(std::abs(WrapAngle(r.pose.yaw_rad - p.truth.yaw_rad)), 0.005);
  // The covariance is a real one: symmetric positive definite and small for a good match.
  EXPECT_TRUE(r.covariance.isApprox(r.covariance.transpose()));
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix3d>(r.covariance).info(), Eigen::Success);
  EXPECT_LT(r.covariance(0, 0), 1e-3);
}

// The laser_loc task thins the scan for the refinement (refine_spacing_m): a thinned scan has
// no two kept points closer than the spacing along the scan, is matched as accurately, and
// counts as the whole scan's information (its covariance and its corridor test are not those of
// a scan with fewer returns).
TEST(ScanMatcherTest, AThinnedScanIsRefinedAsAccuratelyWithFewerPoints) {
  const Pair p = MakePair({0.0, 0.0, 0.0}, {0.5, 0.2, 0.15});
  const Pose2d guess{p.truth.x_m + 0.1, p.truth.y_m - 0.05, p.truth.yaw_rad + 0.05};
  ScanMatchParams thin;
  thin.refine_spacing_m = 0.05;
  ScanMatcher all_points, thinned(thin);
  for (ScanMatcher* m : {&all_points, &thinned}) {
    ASSERT_TRUE(m->SetReference(p.rx, p.ry));
    ASSERT_TRUE(m->SetCurrent(p.cx, p.cy));
  }
  const MatchResult a = all_points.Match(guess), t = thinned.Match(guess);
  ASSERT_TRUE(a.ok);
  ASSERT_TRUE(t.ok);
  EXPECT_EQ(a.points, static_cast<int>(p.cx.size()));
  EXPECT_LT(t.points, a.points * 3 / 4);  // the walls within 2 m are sampled every 1-2 cm
  // Every kept point is at least the spacing from the one kept before it, in scan order.
  double x = p.cx[0], y = p.cy[0];
  int kept = 1;
  for (size_t i = 1; i < p.cx.size(); ++i) {
    if (std::hypot(p.cx[i] - x, p.cy[i] - y) < thin.refine_spacing_m) continue;
    x = p.cx[i], y = p.cy[i];
    ++kept;
  }
  EXPECT_EQ(t.points, kept);
  EXPECT_LT(std::hypot(t.pose.x_m - p.truth.x_m, t.pose.y_m - p.truth.y_m), 0.01);
  EXPECT_LT(std::abs(WrapAngle(t.pose.yaw_rad - p.truth.yaw_rad)), 0.005);
  for (int i = 0; i < 3; ++i) {
    const double ratio = t.covariance(i, i) / a.covariance(i, i);
    EXPECT_GT(ratio, 0.5) << i;
    EXPECT_LT(ratio, 2.0) << i;  // unscaled it is 3.3: 1.7 times the points ratio, 1.9
  }
  EXPECT_NEAR(t.min_info, a.min_info, 0.5 * a.min_info) << a.points << " " << t.points;
}

TEST(ScanMatcherTest, FullHeadingSearchRecoversAnyInitialHeading) {
  const Pair p = MakePair({0.0, 0.0, 0.0}, {0.3, -0.2, 2.4});
  ScanMatcher m;
  ASSERT_TRUE(m.SetReference(p.rx, p.ry));
  ASSERT_TRUE(m.SetCurrent(p.cx, p.cy));
  const MatchResult r = m.Match({p.truth.x_m, p.truth.y_m, 0.0});  // 2.4 rad off
  ASSERT_TRUE(r.ok);
  EXPECT_LT(std::abs(WrapAngle(r.pose.yaw_rad - p.truth.yaw_rad)), 0.01);
  EXPECT_LT(std::hypot(r.pose.x_m - p.truth.x_m, r.pose.y_m - p.truth.y_m), 0.02);
}

// A featureless corridor (walls 2 m apart, longer than the laser's 5.6 m range): nothing fixes
// the position along it. The match keeps the guess's (here 0.3 m off the truth along the axis),
// fixes the rest, flags the axis and gives it a 1 m sigma; without that the refinement slides
// with the normals' noise and claims millimetres.
TEST(ScanMatcherTest, AlongAFeaturelessCorridorTheGuessStandsAndTheCovarianceSaysSo) {
  const std::vector<std::array<double, 4>> corridor = {{-30, 1, 30, 1}, {-30, -1, 30, -1}};
  const Pose2d ref{0.0, 0.0, 0.0}, cur{2.0, 0.1, 0.05};
  Pair p;
  testing::SegmentScan(ref, corridor, 5.6, 0.003, &p.rx, &p.ry);
  testing::SegmentScan(cur, corridor, 5.6, 0.003, &p.cx, &p.cy);
  p.truth = Between(ref, cur);
  ScanMatchParams params;
  params.degenerate_info = 2.0;  // exploration's (explore.match_degenerate_info)
  ScanMatcher m(params);
  ASSERT_TRUE(m.SetReference(p.rx, p.ry));
  ASSERT_TRUE(m.SetCurrent(p.cx, p.cy));
  const Pose2d guess{p.truth.x_m + 0.3, p.truth.y_m + 0.05, p.truth.yaw_rad + 0.02};
  const MatchResult r = m.Match(guess);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.degenerate);
  EXPECT_GT(std::abs(r.degenerate_dx), 0.99);  // the axis is x
  EXPECT_LT(r.min_info, params.degenerate_info);
  EXPECT_NEAR(r.pose.x_m, guess.x_m, 0.01);    // along the axis: the guess's
  EXPECT_NEAR(r.pose.y_m, p.truth.y_m, 0.01);  // across it and the heading: the scans'
  EXPECT_NEAR(r.pose.yaw_rad, p.truth.yaw_rad, 0.005);
  EXPECT_GT(r.covariance(0, 0), 0.9);  // (1 m)^2 along the axis
  EXPECT_LT(r.covariance(1, 1), 1e-3);
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix3d>(r.covariance).info(), Eigen::Success);
}

// A thin wall (0.2 m thick) in a room, the reference on one side of it and the current scan on
// the other: each laser sees its own face. Pairing the two faces would pull the match 0.2 m
// across the wall; only points whose reference surface faces the current laser pair up.
TEST(ScanMatcherTest, TheTwoFacesOfAThinWallAreNotPaired) {
  const std::vector<std::array<double, 4>> room = {
      {-4, -3, 4, -3},   {4, -3, 4, 3},       {4, 3, -4, 3},       {-4, 3, -4, -3},
      {-1, 0.1, 1, 0.1}, {-1, -0.1, 1, -0.1}, {-1, -0.1, -1, 0.1}, {1, -0.1, 1, 0.1}};
  const Pose2d ref{0.0, 1.0, 0.0}, cur{0.3, -1.0, 0.2};
  Pair p;
  testing::SegmentScan(ref, room, 5.6, 0.002, &p.rx, &p.ry);
  testing::SegmentScan(cur, room, 5.6, 0.002, &p.cx, &p.cy);
  p.truth = Between(ref, cur);
  ScanMatcher m;
  ASSERT_TRUE(m.SetReference(p.rx, p.ry));
  ASSERT_TRUE(m.SetCurrent(p.cx, p.cy));
  const MatchResult r = m.Match({p.truth.x_m + 0.05, p.truth.y_m + 0.1, p.truth.yaw_rad + 0.02});
  ASSERT_TRUE(r.ok);
  EXPECT_LT(std::hypot(r.pose.x_m - p.truth.x_m, r.pose.y_m - p.truth.y_m), 0.01);
  EXPECT_LT(std::abs(WrapAngle(r.pose.yaw_rad - p.truth.yaw_rad)), 0.005);
}

TEST(ScanMatcherTest, CeresAndTheAllocationFreeRefinementAgree) {
  const Pair p = MakePair({0.5, 0.5, 0.3}, {0.8, 0.4, 0.1});
  ScanMatcher m;
  ASSERT_TRUE(m.SetReference(p.rx, p.ry));
  ASSERT_TRUE(m.SetCurrent(p.cx, p.cy));
  const Pose2d start{p.truth.x_m + 0.05, p.truth.y_m - 0.04, p.truth.yaw_rad + 0.03};
  const MatchResult a = m.Refine(start);
  const MatchResult b = RefineWithCeres(m, start);
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_NEAR(a.pose.x_m, b.pose.x_m, 1e-3);
  EXPECT_NEAR(a.pose.y_m, b.pose.y_m, 1e-3);
  EXPECT_NEAR(a.pose.yaw_rad, b.pose.yaw_rad, 1e-3);
  EXPECT_NEAR(b.pose.x_m, p.truth.x_m, 0.01);
}

TEST(ScanMatcherTest, EmptyAndDegenerateScansAreRefusedNotCrashedOn) {
  ScanMatcher m;
  const std::vector<double> none;
  EXPECT_FALSE(m.SetReference(none, none));
  EXPECT_FALSE(m.SetCurrent(none, none));
  EXPECT_FALSE(m.MatchDisks({}).ok);
  EXPECT_FALSE(m.Refine({}).ok);
  const std::vector<double> nan(50, std::numeric_limits<double>::quiet_NaN());
  m.SetCurrent(nan, nan);
  const MatchResult r = m.Match({});
  EXPECT_FALSE(r.ok);
}

TEST(ScanMatcherTest, MatchingAndTheEkfAllocateNothingOnceBuilt) {
  // What a real-time localization task does per release.
  const Pair p = MakePair({0.0, 0.0, 0.0}, {0.4, 0.1, 0.2});
  ScanMatcher m;
  PoseEkf ekf;
  int64_t allocations = 0;
  {
    toponav::testing::ScopedAllocationCount count;
    for (int i = 0; i < 5; ++i) {
      m.SetReference(p.rx, p.ry);
      m.SetCurrent(p.cx, p.cy);
      const MatchResult r = m.Match({0.2, 0.3, 0.0});
      ekf.Predict(0.2, 0.1, 0.02);
      ekf.UpdatePose(r.pose, r.covariance);
    }
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace toponav::algorithms
