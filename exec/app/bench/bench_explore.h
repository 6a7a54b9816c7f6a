// `toponav bench explore`: exploration from nothing (thesis chapter 3) with the vantage-point
// explorer and the frontier peer (explore_lite's algorithm) in the same process, from the same
// start, with the same robot, navigator, executive and rates; scored like thesis tables 3.1 and
// 3.2 (nodes, path length, coverage with and without overlap) and by time to coverage.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"

#include "algorithms/geometry/pose2d.h"
#include "exec/app/config/config.h"

namespace toponav::app::bench {

struct BenchExploreArgs {
  Config config;
  std::string scenario;  // scenario YAML (its world and start; its goals are ignored)
  std::string world;     // or a world (the free spot nearest its centre, or --start)
  bool has_start = false;
  algorithms::Pose2d start;
  // > 0 (with --world, no --start): this many starts, spread over the world (the reachable free
  // spot nearest the centre of each quadrant, 1: of the world), each run with every method.
  int starts = 0;
  std::string method = "both";  // vantage | frontier | both
  std::string out_dir = "out/bench_explore";
  bool quiet = false;  // no progress on stderr
};

// Fills *out: {"world", "start", "free_area_m2", "runs": [...]} (docs/benchmarks/exploration.md);
// returns the exit code (2 on bad input).
int BenchExplore(const BenchExploreArgs& args, nlohmann::json* out);

// The starts of BenchExploreArgs::starts on `world`: reachable from its central free spot by a
// disk of `clearance_m`.
std::vector<algorithms::Pose2d> SpreadStarts(const algorithms::OccupancyGrid& world,
                                             const algorithms::Pose2d& centre, double clearance_m,
                                             int count);

}  // namespace toponav::app::bench
