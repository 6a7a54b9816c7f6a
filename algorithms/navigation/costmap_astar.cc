#include "algorithms/navigation/costmap_astar.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace toponav::algorithms {

namespace {

// Eq. A.1 with the goal's heading vector computed once per search.
struct Heuristic {
  Heuristic(const Pose2d& goal, double bias, double floor_m)
      : x_m(goal.x_m),
        y_m(goal.y_m),
        cos_yaw(std::cos(goal.yaw_rad)),
        sin_yaw(std::sin(goal.yaw_rad)),
        tau_b(bias),
        min_dist_m(floor_m) {}
  double operator()(double cx_m, double cy_m) const {
    const double dx = x_m - cx_m, dy = y_m - cy_m;
    const double d = std::hypot(dx, dy);
    if (d < 1e-9) return 0.0;
    const double dot = (cos_yaw * dx + sin_yaw * dy) / d;
    return d + tau_b / std::max(d, min_dist_m) * (1.0 - dot);
  }
  double x_m, y_m, cos_yaw, sin_yaw, tau_b, min_dist_m;
};

}  // namespace

double TargetOrientationHeuristic(double x_m, double y_m, const Pose2d& goal, double tau_b,
                                  double min_dist_m) {
  return Heuristic(goal, tau_b, min_dist_m)(x_m, y_m);
}

CostmapAstar::CostmapAstar(size_t cells)
    : g_(cells, 0.0f), parent_(cells, -1), visit_(cells, 0), path_(cells) {
  heap_.reserve(8 * cells);
}

bool CostmapAstar::Plan(const LocalCostmap& map, const Pose2d& start, const Pose2d& target,
                        const AstarCost& cost) {
  path_len_ = 0;
  const int n = map.size();
  if (static_cast<size_t>(n) * static_cast<size_t>(n) > g_.size()) return false;
  const double res = map.resolution_m();
  const int sx = map.CellX(start.x_m), sy = map.CellY(start.y_m);
  const int gx = map.CellX(target.x_m), gy = map.CellY(target.y_m);
  if (!map.InBounds(sx, sy) || !map.InBounds(gx, gy)) return false;
  const auto free = [&](int cx, int cy) {
    return map.InBounds(cx, cy) && map.Distance(cx, cy) >= cost.robot_radius_m;
  };
  const auto step_cost = [&](int cx, int cy, double length_m) {
    const double near = std::max(0.0, 1.0 - map.Distance(cx, cy) / cost.inflation_m);
    return length_m * (1.0 + cost.cost_scale * near);
  };
  const Heuristic heuristic(target, cost.tau_b, res);
  if (++generation_ == 0) {
    std::fill(visit_.begin(), visit_.end(), 0);
    generation_ = 1;
  }
  heap_.clear();
  const auto push = [&](float f, int32_t idx) {
    heap_.emplace_back(f, idx);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  };
  const int32_t start_idx = static_cast<int32_t>(map.Index(sx, sy));
  const int32_t goal_idx = static_cast<int32_t>(map.Index(gx, gy));
  g_[start_idx] = 0.0f;
  parent_[start_idx] = -1;
  visit_[start_idx] = generation_;
  push(0.0f, start_idx);
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool found = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [f, idx] = heap_.back();
    heap_.pop_back();
    if (idx == goal_idx) {
      found = true;
      break;
    }
    const int x = idx % n, y = idx / n;
    const float g_here = g_[idx];
    const double h_here = heuristic(map.CellCentreX(x), map.CellCentreY(y));
    if (f > g_here + static_cast<float>(h_here) + 1e-4f) continue;  // stale entry
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!free(nx, ny)) continue;
      if (k >= 4 && (!free(x + kDx[k], y) || !free(x, y + kDy[k]))) continue;  // no corner cut
      const int32_t nidx = static_cast<int32_t>(map.Index(nx, ny));
      const float ng = g_here + static_cast<float>(step_cost(nx, ny, k < 4 ? res : res * M_SQRT2));
      if (visit_[nidx] == generation_ && ng >= g_[nidx]) continue;
      visit_[nidx] = generation_;
      g_[nidx] = ng;
      parent_[nidx] = idx;
      const double h = heuristic(map.CellCentreX(nx), map.CellCentreY(ny));
      if (heap_.size() + 1 > heap_.capacity()) return false;  // never grow in a task
      push(ng + static_cast<float>(h), nidx);
    }
  }
  if (!found) return false;
  // Walk back from the goal, then reverse.
  for (int32_t idx = goal_idx; idx >= 0 && path_len_ < path_.size(); idx = parent_[idx]) {
    path_[path_len_++] = {map.CellCentreX(idx % n), map.CellCentreY(idx / n), 0.0};
    if (idx == start_idx) break;
  }
  std::reverse(path_.begin(), path_.begin() + static_cast<std::ptrdiff_t>(path_len_));
  path_[path_len_ - 1] = target;
  return true;
}

}  // namespace toponav::algorithms
