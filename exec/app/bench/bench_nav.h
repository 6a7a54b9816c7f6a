// `toponav bench nav`: the scenario in simulation with each navigation controller in the same
// process (the thesis's reactive navigator and the A* + DWA baseline), scored like thesis tables
// 2.1 and 2.3 (time, normalized path length, arrival heading error) and, for BARN worlds, with
// the challenge's success rule and score.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/pose2d.h"
#include "exec/app/config/config.h"

namespace toponav::app::bench {

struct BenchNavArgs {
  Config config;
  std::string scenario;  // scenario YAML, or empty with `world` (BARN: the challenge's start/goal)
  std::string world;
  std::string planner = "both";  // reactive | astar-dwa | both
  std::string out_dir = "out/bench_nav";
};

// Fills *out; returns the exit code (2 on bad input).
int BenchNav(const BenchNavArgs& args, nlohmann::json* out);

// Length of the shortest collision-free path (8-connected grid, cells whose centre keeps
// clearance_m from every wall) through the poses in order; < 0 when a leg has no path.
double ShortestTourLength(const algorithms::OccupancyGrid& world, const algorithms::Pose2d& start,
                          const std::vector<algorithms::Pose2d>& goals, double clearance_m);

// For each goal, whether the robot's disk can get there from `start` on the same grid (the
// goal's own cell may sit within the clearance, as in ShortestTourLength): one flood from the
// start. It tells a goal no planner could reach apart from a planner's failure.
std::vector<bool> ReachableGoals(const algorithms::OccupancyGrid& world,
                                 const algorithms::Pose2d& start,
                                 const std::vector<algorithms::Pose2d>& goals, double clearance_m);

}  // namespace toponav::app::bench
