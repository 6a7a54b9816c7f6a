// The global loop of the exploration by vantage points (section 3.6) on simulated worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "algorithms/exploration/vantage_explorer.h"
#include "algorithms/geometry/occupancy_grid.h"
#include "tests/support/explore_worlds.h"

namespace toponav::algorithms {
namespace {

using namespace explore_test;  // NOLINT(google-build-using-namespace): the tests' worlds

TEST(VantageExplorerTest, ExploresBothRoomsThroughTheDoorAndEndsOnItsOwn) {
  const OccupancyGrid world = TwoRooms();
  VantageParams p;
  VantageExplorer ex(p);
  int blind_moves = 0;
  const std::vector<Pose2d> bases =
      ExploreByTeleport(world, {1.5, 2.0, 0.0}, &ex, 2000, &blind_moves);
  // A base point with no direction left back-traces to one that has; it never borrows that
  // base point's bearing to move from where it stands (a bug we had: goals behind walls).
  EXPECT_EQ(blind_moves, 0);
  EXPECT_EQ(ex.state(), ExploreState::kFinished);
  EXPECT_NE(ex.end(), ExploreEnd::kTimeout);
  bool right_room = false;
  for (const Pose2d& b : bases) right_room |= b.x_m > 6.5;
  std::string where;
  for (const Pose2d& b : bases)
    where += " (" + std::to_string(b.x_m) + ", " + std::to_string(b.y_m) + ")";
  EXPECT_TRUE(right_room) << bases.size() << " base points:" << where << " end "
                          << ExploreEndName(ex.end());
  EXPECT_GE(bases.size(), 2u);
  EXPECT_LE(bases.size(), 20u);  // compact: not a base point every step
  // Every base point is in free space; parents form a tree rooted at the first.
  for (size_t i = 0; i < bases.size(); ++i) {
    EXPECT_FALSE(world.OccupiedAt(bases[i].x_m, bases[i].y_m));
    EXPECT_LT(ex.parents()[i], static_cast<int32_t>(i));
  }
  EXPECT_EQ(ex.parents()[0], -1);
}

// From wherever it starts, every move follows a direction of the bubble the robot stands in:
// back-tracing goes to the base point that has the direction (it once moved along another base
// point's bearing from here, into walls), and a return the navigator gave up on settles where
// the robot is rather than deciding as if it were back.
TEST(VantageExplorerTest, EveryMoveFollowsTheBubbleTheRobotStandsIn) {
  const OccupancyGrid world = CorridorWithRooms();
  for (double sx : {0.8, 7.0, 13.0}) {
    VantageExplorer ex(VantageParams{});
    int blind_moves = 0;
    const std::vector<Pose2d> bases =
        ExploreByTeleport(world, {sx, 0.8, 0.0}, &ex, 3000, &blind_moves);
    EXPECT_EQ(blind_moves, 0) << "start x " << sx;
    EXPECT_EQ(ex.state(), ExploreState::kFinished);
    EXPECT_NE(ex.end(), ExploreEnd::kTimeout);
    EXPECT_GE(bases.size(), 4u);  // it goes somewhere: not one base point and an end
  }
}

// The back-trace search spread over Steps makes the same decisions as one made at once: the same
// base points in the same order, whatever the number of base points searched per step.
TEST(VantageExplorerTest, TheSpreadBackTraceSearchDecidesAsAnUnboundedOne) {
  const OccupancyGrid world = CorridorWithRooms();
  std::vector<std::vector<Pose2d>> runs;
  for (int per_step : {1, 3, 1000}) {
    VantageParams p;
    p.search_per_step = per_step;
    VantageExplorer ex(p);
    runs.push_back(ExploreByTeleport(world, {7.0, 0.8, 0.0}, &ex, 20000));
    EXPECT_EQ(ex.state(), ExploreState::kFinished) << per_step;
  }
  ASSERT_GE(runs[0].size(), 4u);
  for (size_t r = 1; r < runs.size(); ++r) {
    ASSERT_EQ(runs[r].size(), runs[0].size()) << r;
    for (size_t i = 0; i < runs[0].size(); ++i) {
      EXPECT_EQ(runs[r][i].x_m, runs[0][i].x_m) << r << " " << i;
      EXPECT_EQ(runs[r][i].y_m, runs[0][i].y_m) << r << " " << i;
    }
  }
}

TEST(VantageExplorerTest, AClosedRoomEndsCoveredOrWithNoDirectionNotByTimeout) {
  OccupancyGrid world(60, 60, 0.05, -1.5, -1.5);
  for (double a = 0.0; a < 2.0 * M_PI; a += 0.01)
    world.FillDisk(1.2 * std::cos(a), 1.2 * std::sin(a), 0.05);
  VantageExplorer ex(VantageParams{});
  const std::vector<Pose2d> bases = ExploreByTeleport(world, {0.0, 0.0, 0.0}, &ex, 500);
  EXPECT_EQ(ex.state(), ExploreState::kFinished);
  EXPECT_TRUE(ex.end() == ExploreEnd::kCovered || ex.end() == ExploreEnd::kNoDirection);
  EXPECT_EQ(bases.size(), 1u);  // nothing to see beyond the walls: no move
}

// A start in a cluttered passage (as in COLD Saarbruecken seq2): a 1.3 m corridor with a chair
// leg 1.4 m ahead and one 1.4 m behind. No direction has a clear tau_s step, so the thesis's
// decision (and the second pass) has none; the first base point's short-step pass gets out.
TEST(VantageExplorerTest, AStartInAClutteredPassageLeavesByAShortStep) {
  OccupancyGrid world(60, 260, 0.05, -1.5, -6.5);
  for (double y = -6.0; y <= 6.0; y += 0.05) {
    world.FillDisk(-0.75, y, 0.1);
    world.FillDisk(0.75, y, 0.1);
  }
  for (double x = -0.75; x <= 0.75; x += 0.05) {
    world.FillDisk(x, -6.0, 0.1);
    world.FillDisk(x, 6.0, 0.1);
  }
  world.FillDisk(0.0, 1.4, 0.05);
  world.FillDisk(0.0, -1.4, 0.05);
  for (bool short_step : {false, true}) {
    VantageParams p;
    if (!short_step) p.local.short_step_m = p.local.tau_s_m;  // the pass is then the second's
    VantageExplorer ex(p);
    const std::vector<Pose2d> bases = ExploreByTeleport(world, {0.0, 0.0, 0.0}, &ex, 3000);
    EXPECT_EQ(ex.state(), ExploreState::kFinished) << short_step;
    if (short_step) {
      EXPECT_GE(bases.size(), 3u);  // out of the clutter and on along the corridor
    } else {
      EXPECT_EQ(bases.size(), 1u);
      EXPECT_EQ(ex.end(), ExploreEnd::kNoDirection);
    }
  }
}

TEST(VantageExplorerTest, NoNewBasePointBeforeTheTimeoutEndsIt) {
  VantageParams p;
  p.no_progress_s = 5.0;
  VantageExplorer ex(p);
  std::vector<float> xs, ys;
  ExploreInput in;
  in.scan_new = true;
  in.v_mps = 1.0;  // never still: it never looks around
  for (int i = 0; i < 40 && ex.state() != ExploreState::kFinished; ++i) {
    in.now_s = 0.2 * i;
    ex.Step(in);
  }
  EXPECT_EQ(ex.state(), ExploreState::kFinished);
  EXPECT_EQ(ex.end(), ExploreEnd::kTimeout);
}

}  // namespace
}  // namespace toponav::algorithms
