#include "algorithms/topomap/route_planner.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace toponav::algorithms {

RoutePlanner::RoutePlanner(std::span<const Pose2d> nodes, double max_edge_m)
    : nodes_(nodes.begin(), nodes.end()) {
  const size_t n = nodes_.size();
  offsets_.assign(n + 1, 0);
  // Edges between nodes within max_edge_m (both directions), in CSR form. A node grid makes this
  // O(n) for evenly spread nodes; the quadratic scan is fine up to a few thousand.
  std::vector<std::vector<std::pair<int32_t, double>>> adj(n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const double d = std::hypot(nodes_[i].x_m - nodes_[j].x_m, nodes_[i].y_m - nodes_[j].y_m);
      if (d > max_edge_m) continue;
      adj[i].push_back({static_cast<int32_t>(j), d});
      adj[j].push_back({static_cast<int32_t>(i), d});
    }
  }
  Build(adj);
}

RoutePlanner::RoutePlanner(std::span<const Pose2d> nodes,
                           std::span<const std::pair<int32_t, int32_t>> edges, double reach_m)
    : nodes_(nodes.begin(), nodes.end()), reach_m_(reach_m), on_edges_(true) {
  const size_t n = nodes_.size();
  std::vector<std::vector<std::pair<int32_t, double>>> adj(n);
  for (const auto& [a, b] : edges) {
    if (a < 0 || b < 0 || static_cast<size_t>(a) >= n || static_cast<size_t>(b) >= n) continue;
    const Pose2d &pa = nodes_[static_cast<size_t>(a)], &pb = nodes_[static_cast<size_t>(b)];
    const double d = std::hypot(pa.x_m - pb.x_m, pa.y_m - pb.y_m);
    adj[static_cast<size_t>(a)].push_back({b, d});
    adj[static_cast<size_t>(b)].push_back({a, d});
  }
  Build(adj);
}

void RoutePlanner::Build(const std::vector<std::vector<std::pair<int32_t, double>>>& adj) {
  const size_t n = nodes_.size();
  offsets_.assign(n + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    offsets_[i + 1] = offsets_[i] + static_cast<int32_t>(adj[i].size());
    for (const auto& [h, c] : adj[i]) {
      heads_.push_back(h);
      costs_.push_back(c);
    }
  }
  dist_.assign(n, 0.0);
  parent_.assign(n, -1);
  starts_.assign(n, Candidate{});
  goals_.assign(n, Candidate{});
  heap_.reserve(heads_.size() + n + 1);
  path_.assign(n, 0);
}

void RoutePlanner::TracePath(int32_t t) {
  path_len_ = 0;
  for (int32_t v = t; v >= 0 && path_len_ < path_.size(); v = parent_[static_cast<size_t>(v)]) {
    path_[path_len_++] = v;
  }
  std::reverse(path_.begin(), path_.begin() + static_cast<std::ptrdiff_t>(path_len_));
}

bool RoutePlanner::Relax(int32_t target) {
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [d, u] = heap_.back();
    heap_.pop_back();
    if (d > dist_[static_cast<size_t>(u)]) continue;
    if (u == target) break;
    for (int32_t a = offsets_[static_cast<size_t>(u)]; a < offsets_[static_cast<size_t>(u) + 1];
         ++a) {
      const int32_t v = heads_[static_cast<size_t>(a)];
      const double nd = d + costs_[static_cast<size_t>(a)];
      if (nd >= dist_[static_cast<size_t>(v)]) continue;
      if (heap_.size() == heap_.capacity()) return false;  // cannot happen: one push per relaxation
      dist_[static_cast<size_t>(v)] = nd;
      parent_[static_cast<size_t>(v)] = u;
      heap_.emplace_back(nd, v);
      std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
    }
  }
  return true;
}

size_t RoutePlanner::PlanOnEdges(const Pose2d& robot, const Pose2d& goal, double goal_spacing_m,
                                 std::span<Pose2d> out) {
  std::fill(dist_.begin(), dist_.end(), std::numeric_limits<double>::infinity());
  std::fill(parent_.begin(), parent_.end(), -1);
  heap_.clear();
  // The legs' candidates once, for the flat search and the hierarchy's table alike.
  starts_n_ = LegCandidates(robot, starts_.data());
  goals_n_ = LegCandidates(goal, goals_.data());
  // Start nodes: in reach of the robot with a clear leg (any in reach when none has one).
  const auto starts_end = starts_.begin() + static_cast<std::ptrdiff_t>(starts_n_);
  const bool clear_start =
      std::any_of(starts_.begin(), starts_end, [](const Candidate& c) { return c.clear; });
  for (size_t i = 0; i < starts_n_; ++i) {
    if (clear_start && !starts_[i].clear) continue;
    dist_[static_cast<size_t>(starts_[i].node)] = starts_[i].d;
    heap_.emplace_back(starts_[i].d, starts_[i].node);
  }
  std::make_heap(heap_.begin(), heap_.end(), std::greater<>());
  if (!Relax(-1)) return 0;
  // The goal node: the least total length over those with a clear leg (any when none has one).
  int32_t t = -1;
  for (int clear = 1; clear >= 0 && t < 0; --clear) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < goals_n_; ++j) {
      if (clear && !goals_[j].clear) continue;
      const double total = dist_[static_cast<size_t>(goals_[j].node)] + goals_[j].d;
      if (!(total < best)) continue;
      best = total;
      t = goals_[j].node;
    }
  }
  if (t < 0) return 0;
  TracePath(t);
  if (table_ != nullptr && table_->ok()) {
    // Through the hierarchy: the table's route between the ends it picks, measured against the
    // flat route just found (the same legs and graph). The traced route's own length counts (its
    // next hops come from different queries).
    const double flat = PathLength(robot, goal);
    double length = 0.0;
    const auto [hs, ht] = TableEnds(&length);
    if (hs >= 0) {
      TraceTable(hs, ht);
      const double walked = PathLength(robot, goal);
      const double gap = flat > 0.0 ? (walked - flat) / flat : 0.0;
      ++stats_.routes;
      stats_.gap_sum += gap;
      stats_.gap_max = std::max(stats_.gap_max, gap);
    }
  }
  return EmitGoals(robot, goal, goal_spacing_m, out);
}

size_t RoutePlanner::EmitGoals(const Pose2d& robot, const Pose2d& goal, double goal_spacing_m,
                               std::span<Pose2d> out) const {
  // Goals along robot -> path nodes -> g*, every `spacing` along each leg and at every node,
  // each heading along its leg (eq. 5.5); the spacing widens so that the route fits `out`.
  const double length = PathLength(robot, goal);
  Pose2d from = robot;
  const double spacing =
      std::max(goal_spacing_m, length / static_cast<double>(std::max<size_t>(1, out.size() / 2)));
  size_t count = 0;
  from = robot;
  for (size_t k = 0; k <= path_len_ && count + 1 < out.size(); ++k) {
    const Pose2d to = k < path_len_ ? nodes_[static_cast<size_t>(path_[k])] : goal;
    const double dx = to.x_m - from.x_m, dy = to.y_m - from.y_m, leg = std::hypot(dx, dy);
    const double heading = std::atan2(dy, dx);
    const int pieces = static_cast<int>(std::ceil(leg / spacing));
    for (int j = 1; j <= pieces && count + 1 < out.size(); ++j) {
      if (k == path_len_ && j == pieces) break;  // g* itself, with its heading, comes last
      const double f = static_cast<double>(j) / pieces;
      out[count++] = {from.x_m + f * dx, from.y_m + f * dy, heading};
    }
    from = to;
  }
  // No goal right before g* or right at the robot.
  while (count > 0 && std::hypot(out[count - 1].x_m - goal.x_m, out[count - 1].y_m - goal.y_m) <
                          0.5 * goal_spacing_m) {
    --count;
  }
  size_t first = 0;
  while (first < count && std::hypot(out[first].x_m - robot.x_m, out[first].y_m - robot.y_m) <
                              0.5 * goal_spacing_m) {
    ++first;
  }
  if (first > 0) std::copy(out.begin() + first, out.begin() + count, out.begin());
  count -= first;
  out[count++] = goal;
  return count;
}

double RoutePlanner::PathLength(const Pose2d& robot, const Pose2d& goal) const {
  double length = 0.0;
  Pose2d at = robot;
  for (size_t k = 0; k < path_len_; ++k) {
    const Pose2d& b = nodes_[static_cast<size_t>(path_[k])];
    length += std::hypot(b.x_m - at.x_m, b.y_m - at.y_m);
    at = b;
  }
  return length + std::hypot(goal.x_m - at.x_m, goal.y_m - at.y_m);
}

size_t RoutePlanner::LegCandidates(const Pose2d& at, Candidate* out) const {
  size_t count = 0;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const double d = std::hypot(nodes_[i].x_m - at.x_m, nodes_[i].y_m - at.y_m);
    if (d > reach_m_) continue;
    const auto node = static_cast<int32_t>(i);
    out[count++] = {node, d, !leg_clear_ || leg_clear_(node, at.x_m, at.y_m)};
  }
  return count;
}

std::pair<int32_t, int32_t> RoutePlanner::TableEnds(double* length) const {
  // The legs PlanOnEdges found (clear ones first, any in reach when none is), for the pair of
  // least total length robot -> s -> ... -> t -> goal.
  const size_t ns = starts_n_, nt = goals_n_;
  int32_t best_s = -1, best_t = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int clear_s = 1; clear_s >= 0 && best_s < 0; --clear_s) {
    for (int clear_t = 1; clear_t >= 0 && best_s < 0; --clear_t) {
      for (size_t i = 0; i < ns; ++i) {
        if (clear_s && !starts_[i].clear) continue;
        for (size_t j = 0; j < nt; ++j) {
          if (clear_t && !goals_[j].clear) continue;
          const double total =
              starts_[i].d + table_->Cost(starts_[i].node, goals_[j].node) + goals_[j].d;
          if (!(total < best)) continue;
          best = total;
          best_s = starts_[i].node;
          best_t = goals_[j].node;
        }
      }
    }
  }
  *length = best;
  return {best_s, best_t};
}

void RoutePlanner::TraceTable(int32_t s, int32_t t) {
  path_len_ = 0;
  for (int32_t v = s; v >= 0 && path_len_ < path_.size(); v = v == t ? -1 : table_->Next(v, t))
    path_[path_len_++] = v;
}

int32_t RoutePlanner::Nearest(double x_m, double y_m, double max_m) const {
  int32_t best = -1;
  double best_d = max_m;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const double d = std::hypot(nodes_[i].x_m - x_m, nodes_[i].y_m - y_m);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int32_t>(i);
    }
  }
  return best;
}

size_t RoutePlanner::Plan(const Pose2d& robot, const Pose2d& goal, double goal_spacing_m,
                          std::span<Pose2d> out) {
  path_len_ = 0;
  if (out.empty() || nodes_.empty()) return 0;
  if (on_edges_) return PlanOnEdges(robot, goal, goal_spacing_m, out);
  const int32_t s = Nearest(robot.x_m, robot.y_m, reach_m_);
  const int32_t t = Nearest(goal.x_m, goal.y_m, reach_m_);
  if (s < 0 || t < 0) return 0;
  std::fill(dist_.begin(), dist_.end(), std::numeric_limits<double>::infinity());
  std::fill(parent_.begin(), parent_.end(), -1);
  heap_.clear();
  dist_[static_cast<size_t>(s)] = 0.0;
  heap_.emplace_back(0.0, s);
  if (!Relax(t)) return 0;
  if (!std::isfinite(dist_[static_cast<size_t>(t)])) return 0;
  TracePath(t);
  // Goals every goal_spacing_m along the node path (the first one beyond the robot), headings
  // per eq. 5.5, then g*.
  size_t count = 0;
  double since = 0.0;
  for (size_t k = 1; k + 1 < path_len_ && count + 1 < out.size(); ++k) {
    const Pose2d& a = nodes_[static_cast<size_t>(path_[k - 1])];
    const Pose2d& b = nodes_[static_cast<size_t>(path_[k])];
    since += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    if (since < goal_spacing_m) continue;
    const Pose2d& next = nodes_[static_cast<size_t>(path_[k + 1])];
    out[count++] = {b.x_m, b.y_m, std::atan2(next.y_m - b.y_m, next.x_m - b.x_m)};
    since = 0.0;
  }
  // Drop a last intermediate goal that would sit right before g*.
  if (count > 0 && std::hypot(out[count - 1].x_m - goal.x_m, out[count - 1].y_m - goal.y_m) <
                       0.5 * goal_spacing_m) {
    --count;
  }
  out[count++] = goal;
  return count;
}

}  // namespace toponav::algorithms
