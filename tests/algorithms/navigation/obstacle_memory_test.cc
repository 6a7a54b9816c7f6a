// The obstacle memory (eq. 2.13): occluded disks are remembered, disks seen through forgotten.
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

TEST(ObstacleMemoryTest, RemembersOccludedDisksAndForgetsOnesSeenThrough) {
  ObstacleMemory memory(64, 9.0);
  PolarScan polar;
  // Scan 1: a disk 1 m ahead.
  const Disk seen{1.0, 0.0, 0.1, 0};
  std::vector<float> xs = {0.9f}, ys = {0.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {&seen, 1}, polar, 0);
  ASSERT_EQ(memory.size(), 1u);
  // Scan 2 from the same pose sees nothing in that direction (no return): kept (unknown).
  xs = {0.0f};
  ys = {-2.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 1'000'000'000);
  EXPECT_EQ(memory.size(), 1u);
  // Scan 3 sees a wall 3 m ahead through where the disk was: forgotten.
  xs = {3.0f};
  ys = {0.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 2'000'000'000);
  EXPECT_EQ(memory.size(), 0u);
  // Too old: forgotten after the horizon even when occluded.
  memory.Update({0.0, 0.0, 0.0}, {&seen, 1}, polar, 3'000'000'000);
  xs = {0.3f};
  ys = {0.0f};
  polar.Build(xs, ys);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 5'000'000'000);
  EXPECT_EQ(memory.size(), 1u);
  memory.Update({0.0, 0.0, 0.0}, {}, polar, 13'000'000'000);
  EXPECT_EQ(memory.size(), 0u);
}

}  // namespace
}  // namespace toponav::algorithms
