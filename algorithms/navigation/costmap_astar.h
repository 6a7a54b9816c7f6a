// A* on the baseline's costmap (thesis section 2.5, appendix A): 8-connected, no corner cutting;
// a cell is free when its distance to the nearest occupied cell is at least the robot radius
// (the start cell may sit inside that margin: the robot is where it is); a step costs its length
// times 1 + cost_scale * (1 - d / inflation_m) within inflation_m of obstacles. Heuristic,
// eq. A.1 (target-orientation):
//   h(c) = |c_g - c| + tau_b / |c_g - c| * (1 - [cos alpha_g, sin alpha_g] . u(c_g - c))
// with |c_g - c| floored at one cell. Its buffers are sized at construction for a costmap of
// `cells` cells; Plan does not allocate, and gives up rather than grow its heap. One object per
// thread: the navigator plans with its own, or the drive task hands a costmap copy to a worker
// that plans with another (tasks/nav/nav_task.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/navigation/local_costmap.h"

namespace toponav::algorithms {

struct AstarCost {
  double robot_radius_m = 0.177;
  double inflation_m = 0.5;
  double cost_scale = 3.0;
  double tau_b = 0.5;  // eq. A.1 bias
};

// Eq. A.1.
double TargetOrientationHeuristic(double x_m, double y_m, const Pose2d& goal, double tau_b,
                                  double min_dist_m);

class CostmapAstar {
 public:
  explicit CostmapAstar(size_t cells);
  // The path from `start` to `target` over `map` (whose cell count is at most `cells`), its last
  // point `target` itself; false when there is none (or either is outside the window).
  bool Plan(const LocalCostmap& map, const Pose2d& start, const Pose2d& target,
            const AstarCost& cost);
  std::span<const Pose2d> path() const { return {path_.data(), path_len_}; }

 private:
  std::vector<float> g_;
  std::vector<int32_t> parent_;
  std::vector<uint32_t> visit_;  // generation stamp: g_/parent_ valid when == generation_
  uint32_t generation_ = 0;
  std::vector<std::pair<float, int32_t>> heap_;
  std::vector<Pose2d> path_;
  size_t path_len_ = 0;
};

}  // namespace toponav::algorithms
