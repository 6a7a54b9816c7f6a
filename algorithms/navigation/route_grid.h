// The guide's map and search: what the lasers have seen, kept for good, and a route over it.
// Beyond the thesis: chapter 2 leaves the reactive navigator's local minima open, and a goal in
// another room, tens of metres down a corridor, is beyond what any local controller finds. The
// route feeds the controllers' waypoints, as a global planner over a SLAM map feeds Nav2's.
//
// Mapping. A square window of the goals' frame, cell_m cells. Per scan each beam takes one unit
// of evidence from the cells it crosses up to 1.5 cells short of its end (grid_traversal.h) and
// gives kHit to its end cell; a cell
// is occupied at >= kOccupied. An occupied cell blocks every cell whose centre lies within
// block_radius_m of its centre (the robot's body) and raises the cost of those within
// cost_radius_m; both are counts, updated only when a cell changes state. Unknown is free: the
// route is optimistic, as Nav2's allow_unknown, and is searched again as the map grows.
//
// Search. A* over 8-connected cells without corner cutting, octile heuristic (admissible, so the
// route is the cheapest on the current map). A step of length l into a cell costs
//   l * (1 + cost_scale * min(1, near / kNearFull)),   near = occupied cells within cost_radius_m,
// which keeps routes off walls. Cells within start_escape_m of the start may be blocked (the
// robot is where it is) but not occupied; the search ends at the first cell within
// goal_tolerance_m of the goal. Step() expands at most max_expansions cells, so a search over a
// building spreads over several calls; the last complete route stays until a new one replaces it.
// Every buffer is sized at construction; AddScan, Step and Route do not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"
#include "algorithms/topomap/min_heap.h"

namespace toponav::algorithms {

struct RouteGridParams {
  double size_m = 100.0;  // window side, centred on the origin given at construction
  double cell_m = 0.1;
  double block_radius_m = 0.2;  // robot radius and a little
  double cost_radius_m = 0.5;
  double cost_scale = 2.0;
  double start_escape_m = 0.35;
  double goal_tolerance_m = 0.2;
  int max_expansions = 2500;     // per Step
  double point_spacing_m = 0.3;  // between route points
  size_t max_points = 512;
};

// The config keys of RouteGridParams (algorithms/param_table.h).
inline ParamRows<RouteGridParams> RouteGridParamRows() {
  static const ParamRow<RouteGridParams> kRows[] = {
      {"nav.guide_size_m", &RouteGridParams::size_m, 4.0, 400.0, "m",
       "the guide grid's side, centred on the start (at most 2000 cells)"},
      {"nav.guide_cell_m", &RouteGridParams::cell_m, 0.02, 1.0, "m", "the guide grid's cell"},
      {"nav.guide_expansions", &RouteGridParams::max_expansions, 100, 10000000, "",
       "the guide's search expansions per step (2500: about 1 ms)"},
  };
  return kRows;
}

enum class RouteSearch : uint8_t {
  kIdle = 0,         // no goal
  kSearching = 1,    // a search is under way (the previous route, if any, still holds)
  kFound = 2,        // the last search reached the goal
  kUnreachable = 3,  // the last search ran out of cells: no route on what is known
};

class RouteGrid {
 public:
  static constexpr uint8_t kHit = 3;
  static constexpr uint8_t kOccupied = 3;
  static constexpr uint8_t kMaxEvidence = 10;
  static constexpr int kNearFull = 12;

  RouteGrid(const RouteGridParams& params, double centre_x_m, double centre_y_m);

  // Marks a scan: base_link points taken at `robot` (the goals' frame).
  void AddScan(const Pose2d& robot, std::span<const float> xs, std::span<const float> ys);
  // Starts a new search from `start` to `goal` (the current search, if any, is dropped).
  void Search(const Pose2d& start, const Pose2d& goal);
  // Expands up to max_expansions cells of the current search; returns its state.
  RouteSearch Step();
  RouteSearch state() const { return state_; }
  // The last complete route, start to goal, one point every point_spacing_m (the goal itself
  // last, with its heading; the others face the next point). Empty before the first.
  std::span<const Pose2d> route() const { return {route_.data(), route_len_}; }
  size_t last_expansions() const { return last_expansions_; }

  int size() const { return n_; }
  double cell_m() const { return params_.cell_m; }
  bool InBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < n_ && cy < n_; }
  int CellX(double x_m) const;
  int CellY(double y_m) const;
  double CentreX(int cx) const { return origin_x_m_ + (cx + 0.5) * params_.cell_m; }
  double CentreY(int cy) const { return origin_y_m_ + (cy + 0.5) * params_.cell_m; }
  bool Occupied(int cx, int cy) const {
    return InBounds(cx, cy) && evidence_[Index(cx, cy)] >= kOccupied;
  }
  bool Blocked(int cx, int cy) const { return !InBounds(cx, cy) || blocks_[Index(cx, cy)] > 0; }
  bool Known(int cx, int cy) const { return InBounds(cx, cy) && seen_[Index(cx, cy)] != 0; }

 private:
  size_t Index(int cx, int cy) const { return static_cast<size_t>(cy) * n_ + cx; }
  void AddEvidence(int cx, int cy, int delta);
  // Adds `sign` to the block and cost counts around (cx, cy).
  void Stamp(int cx, int cy, int sign);
  bool Passable(int cx, int cy) const;
  float Heuristic(int cx, int cy) const;
  void ExtractRoute(int32_t end_cell);

  RouteGridParams params_;
  int n_;
  double origin_x_m_, origin_y_m_;
  std::vector<uint8_t> evidence_;
  std::vector<uint8_t> seen_;
  std::vector<uint16_t> blocks_;  // occupied cells within block_radius_m
  std::vector<uint16_t> near_;    // occupied cells within cost_radius_m
  std::vector<std::pair<int8_t, int8_t>> block_disk_, cost_disk_;  // stamp offsets
  // The search.
  RouteSearch state_ = RouteSearch::kIdle;
  Pose2d start_, goal_;
  int start_cx_ = 0, start_cy_ = 0, goal_cx_ = 0, goal_cy_ = 0;
  std::vector<float> g_;   // valid for the cells the heap has seen this search
  std::vector<double> f_;  // the heap's keys: g + heuristic
  std::vector<int32_t> parent_;
  std::vector<int32_t> touched_;  // cells the heap has seen this search, forgotten by the next
  IndexedMinHeap heap_;
  size_t expansions_ = 0, last_expansions_ = 0;
  std::vector<int32_t> cells_;  // route cells, goal first (extraction scratch)
  std::vector<Pose2d> route_;
  size_t route_len_ = 0;
};

}  // namespace toponav::algorithms
