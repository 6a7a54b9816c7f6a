// Covering disks (eqs. 2.10-2.12, errata reading): every scan point covered, no disk too large,
// segments split at relative range jumps.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithms/navigation/astar_dwa_navigator.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/navigation/obstacle_memory.h"
#include "algorithms/navigation/potential.h"
#include "algorithms/navigation/reactive_navigator.h"
#include "tests/support/circle_scan.h"

namespace toponav::algorithms {
namespace {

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

}  // namespace
}  // namespace toponav::algorithms
