// The frontier peer: explore_lite's algorithm (m-explore, explore/src/frontier_search.cpp and
// explore.cpp) over a ScanGrid built from the scans, with the same robot, navigator and rates.
//
//   search    a breadth-first search from the robot's cell (or the nearest free cell) through
//             free cells, 4-connected; an unknown cell with a free 4-neighbour that is not yet in
//             a frontier starts a new one, grown 8-connected over such cells (buildNewFrontier).
//   frontier  size (cells), centroid, min_distance (metres from the robot to its nearest cell);
//             kept when size * cell >= min_frontier_size.
//   cost      potential_scale * min_distance * cell - gain_scale * size * cell, exactly as the
//             source computes it: min_distance is already in metres there and is multiplied by
//             the cell size a second time. We keep that (source_scaling: true, the default), so
//             the peer is the program people run; false uses metres once.
//   goal      the cheapest frontier's centroid not within 5 cells of a blacklisted goal.
//   progress  re-planned every planner_period_s (planner_frequency 0.33 Hz); the goal is
//             blacklisted when its min_distance has not shrunk for progress_timeout_s, or when the
//             navigator fails it (move_base's ABORTED); a new plan follows at once.
//   end       no frontier left (ExploreEnd::kCovered).
// The goal carries no heading (NaN: nav arrives on position, nav_types.h), as the vantage
// explorer's: explore_lite sends the identity orientation, and a turn to yaw 0 at every goal
// would charge the peer for an artefact. Buffers are sized at construction; Step does not allocate.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/exploration/scan_grid.h"
#include "algorithms/exploration/vantage_explorer.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct FrontierParams {
  BubbleParams bubble;
  double grid_side_m = 60.0;
  double cell_m = 0.1;
  double potential_scale = 3.0;
  double gain_scale = 1.0;
  double min_frontier_size_m = 0.75;
  double progress_timeout_s = 30.0;
  double planner_period_s = 3.0;  // 1 / planner_frequency
  bool source_scaling = true;
  size_t max_frontiers = 2048;
  size_t max_blacklist = 512;
  double no_progress_s = 180.0;  // no goal reached nor frontier shrinking: the end (kTimeout)
};

// The config keys of FrontierParams (algorithms/param_table.h).
inline ParamRows<FrontierParams> FrontierParamRows() {
  static const ParamRow<FrontierParams> kRows[] = {
      {"explore.potential_scale", &FrontierParams::potential_scale, 0.0, 1e6, "",
       "the frontier peer's weight on distance (explore_lite)"},
      {"explore.gain_scale", &FrontierParams::gain_scale, 0.0, 1e6, "",
       "its weight on frontier size"},
      {"explore.min_frontier_size_m", &FrontierParams::min_frontier_size_m, 0.0, 100.0, "m",
       "its smallest frontier"},
      {"explore.progress_timeout_s", &FrontierParams::progress_timeout_s, 1.0, 3600.0, "s",
       "a goal without progress this long is blacklisted"},
      {"explore.source_scaling", &FrontierParams::source_scaling, 0, 0, "",
       "explore_lite's second multiplication by the cell size"},
      {"explore.grid_size_m", &FrontierParams::grid_side_m, 4.0, 400.0, "m",
       "the peer's occupancy grid side, centred on the start (at most 4000 cells)"},
      {"explore.grid_cell_m", &FrontierParams::cell_m, 0.02, 1.0, "m", "the peer's grid cell"},
  };
  return kRows;
}

struct Frontier {
  uint32_t size = 0;
  double centroid_x_m = 0.0, centroid_y_m = 0.0;
  double min_distance_m = 0.0;
  double cost = 0.0;
};

class FrontierExplorer {
 public:
  FrontierExplorer(const FrontierParams& params, const Pose2d& start);
  ExploreOutput Step(const ExploreInput& in);

  ExploreState state() const { return state_; }
  ExploreEnd end() const { return end_; }
  const std::vector<Frontier>& frontiers() const { return frontiers_; }
  const ScanGrid& grid() const { return grid_; }
  // The goals it drove to (its "vantage points" for the overlap figure).
  const std::vector<Pose2d>& goals() const { return goals_; }
  size_t blacklisted() const { return blacklist_.size(); }
  // The search alone (for tests): fills frontiers() from `robot`, cheapest first.
  void Search(const Pose2d& robot);

 private:
  void Plan(const ExploreInput& in, ExploreOutput* out);
  void BuildFrontier(size_t seed, const Pose2d& robot);
  bool NewFrontierCell(size_t index) const;
  bool Blacklisted(double x_m, double y_m) const;

  FrontierParams params_;
  ScanGrid grid_;
  std::vector<uint8_t> visited_;
  std::vector<uint8_t> in_frontier_;
  std::vector<uint32_t> queue_;
  std::vector<uint32_t> frontier_queue_;
  std::vector<Frontier> frontiers_;
  std::vector<Pose2d> blacklist_;
  std::vector<Pose2d> goals_;
  ExploreState state_ = ExploreState::kMoving;
  ExploreEnd end_ = ExploreEnd::kNone;
  bool has_goal_ = false;
  bool awaiting_end_ = false;  // nav has the goal and has not ended it
  Pose2d goal_;
  double prev_distance_m_ = 0.0;
  double last_progress_s_ = 0.0;
  double last_plan_s_ = -1e9;
  double goal_sent_s_ = 0.0;
  double last_gain_s_ = 0.0;
};

}  // namespace toponav::algorithms
