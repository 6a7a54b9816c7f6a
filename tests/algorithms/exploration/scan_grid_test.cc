// The frontier peer's occupancy grid from scans.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/scan_grid.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "tests/support/explore_worlds.h"

namespace toponav::algorithms {
namespace {

using namespace explore_test;  // NOLINT(google-build-using-namespace): the tests' worlds

TEST(ScanGridTest, RaysClearToTheReturnAndMarkItOccupied) {
  ScanGrid g(10.0, 0.1, 0.0, 0.0, BubbleParams{});
  std::vector<float> xs, ys;  // a wall at x = 2 m over +-20 degrees
  for (double a = -20 * kDeg; a <= 20 * kDeg; a += 0.5 * kDeg) {
    xs.push_back(2.0f);
    ys.push_back(static_cast<float>(2.0 * std::tan(a)));
  }
  g.Integrate({0.0, 0.0, 0.0}, xs, ys);
  EXPECT_EQ(g.state(g.CellX(1.0), g.CellY(0.0)), CellState::kFree);
  EXPECT_EQ(g.state(g.CellX(2.0), g.CellY(0.0)), CellState::kOccupied);
  EXPECT_EQ(g.state(g.CellX(-3.0), g.CellY(0.0)), CellState::kFree);    // open bin: to tau_max
  EXPECT_EQ(g.state(g.CellX(2.5), g.CellY(0.0)), CellState::kUnknown);  // behind the return
}

}  // namespace
}  // namespace toponav::algorithms
