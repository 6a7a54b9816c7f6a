// Navigation in the whole simulated stack: a goal that becomes unreachable fails after the
// progress timeout with its reason while the robot stops safely and goes on to the next goal,
// and the benchmark's reference path length is the true shortest path.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "exec/app/bench/bench_nav.h"
#include "exec/app/session/session.h"

namespace toponav::app {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("toponav_nav_" + std::to_string(getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

TEST(NavSessionTest, GoalCoveredByAnObstacleFailsWithReasonAndTheNextIsReached) {
  const fs::path dir = TempDir("covered");
  // The left room of the built-in world: goal 0 is covered by a post appearing at 1 s; goal 1
  // is free.
  std::ofstream(dir / "s.yaml")
      << "world: " TOPONAV_SOURCE_DIR
         "/config/worlds/two_rooms.yaml\n"
         "start: {x: 1.0, y: 1.0, yaw: 0.0}\n"
         "goals:\n  - {x: 2.5, y: 1.0, yaw: 0.0}\n"
         "  - {x: 1.0, y: 2.5, yaw: 1.57}\n"
         "obstacles:\n  - {appear_s: 1.0, circle: {x: 2.5, y: 1.0, r: 0.3}}\n"
         "time_limit_s: 90\n";
  for (const char* controller : {"reactive", "astar-dwa"}) {
    SimArgs args;
    args.config.nav.controller = *ParseNavController(controller);
    args.config.nav.task.progress_timeout_s = 10.0;
    args.scenario_path = (dir / "s.yaml").string();
    args.out_dir = (dir / controller).string();
    args.quiet = true;
    const SessionResult r = RunSim(args);
    EXPECT_EQ(r.exit_code, 1) << controller;  // it ran, and a goal failed: outcome goal_failed
    ASSERT_EQ(r.goals.size(), 2u);
    EXPECT_NE(r.goals[0].outcome, "arrived") << controller;
    EXPECT_NE(r.goals[0].outcome, "pending") << controller;
    EXPECT_EQ(r.goals[1].outcome, "arrived") << controller;
    EXPECT_EQ(r.collisions, 0) << controller;
    std::ifstream in(dir / controller / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    EXPECT_EQ(summary["navigation"]["goals"][0]["outcome"], r.goals[0].outcome);
    EXPECT_EQ(summary["outcome"], "goal_failed") << controller;
    EXPECT_EQ(summary["exit_code"], 1);
    EXPECT_NE(summary["end_reason"].get<std::string>().find("goal 1 of 2"), std::string::npos)
        << summary["end_reason"];
  }
}

TEST(NavSessionTest, ShortestTourGoesAroundWalls) {
  // A 4 m x 4 m grid with a wall from y = 0 to 3 at x = 2: from (1, 1) to (3, 1) the way goes
  // over the wall's end at y = 3 plus the clearance.
  algorithms::OccupancyGrid g(80, 80, 0.05, 0.0, 0.0);
  for (int y = 0; y < 60; ++y) g.Set(40, y, true);
  const double straight = bench::ShortestTourLength(g, {1.0, 1.0, 0.0}, {{1.0, 3.0, 0.0}}, 0.2);
  EXPECT_NEAR(straight, 2.0, 0.06);
  const double around = bench::ShortestTourLength(g, {1.0, 1.0, 0.0}, {{3.0, 1.0, 0.0}}, 0.2);
  EXPECT_GT(around, 2.0 * std::hypot(1.0, 2.2) - 0.1);
  EXPECT_LT(around, 2.0 * (1.3 + 1.0 * M_SQRT2) + 0.1);  // 8-connected: octile, not Euclidean
  // Sealed off: no path.
  for (int y = 60; y < 80; ++y) g.Set(40, y, true);
  EXPECT_LT(bench::ShortestTourLength(g, {1.0, 1.0, 0.0}, {{3.0, 1.0, 0.0}}, 0.2), 0.0);
}

TEST(NavSessionTest, ReachableGoalsTellsASealedRoomAndAGapTooNarrowApart) {
  // A 4 m x 4 m grid cut by a wall at x = 2 with a 0.3 m gap at y = 3.0-3.3: the robot's 0.4 m
  // disk cannot pass it, so the right half is out of reach; a goal against the wall on the
  // left (its cell within the clearance) is reachable.
  algorithms::OccupancyGrid g(80, 80, 0.05, 0.0, 0.0);
  for (int y = 0; y < 80; ++y) {
    if (y < 60 || y >= 66) g.Set(40, y, true);
  }
  const std::vector<algorithms::Pose2d> goals = {
      {1.0, 3.0, 0.0}, {3.0, 1.0, 0.0}, {1.92, 1.0, 0.0}, {9.0, 9.0, 0.0}};
  const std::vector<bool> r = bench::ReachableGoals(g, {1.0, 1.0, 0.0}, goals, 0.2);
  EXPECT_EQ(r, (std::vector<bool>{true, false, false, false}));
  // Within the clearance (0.18 m from the wall) but one move from the component.
  EXPECT_TRUE(bench::ReachableGoals(g, {1.0, 1.0, 0.0}, {{1.82, 1.0, 0.0}}, 0.2)[0]);
  // A gap the disk fits (0.6 m): the right half is reached.
  for (int y = 56; y < 70; ++y) g.Set(40, y, false);
  EXPECT_TRUE(bench::ReachableGoals(g, {1.0, 1.0, 0.0}, {{3.0, 1.0, 0.0}}, 0.2)[0]);
}

}  // namespace
}  // namespace toponav::app
