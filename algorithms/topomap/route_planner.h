// Navigation along a route on the topological map (thesis section 5.7). The map's nodes (their
// positions) are joined by an edge when they are at most max_edge_m apart; a route from the
// robot to a goal pose g* runs from the node nearest the robot to the node nearest g* by
// Dijkstra, and becomes a goal sequence for the controller: every goal_spacing_m along the node
// path, each with the heading of eq. 5.5,
//     alpha_i = atan2((g_{i+1} - g_i) . e_2, (g_{i+1} - g_i) . e_1),  i < N,
// and g* itself, with its own heading, last. Everything is sized at construction; Plan does not
// allocate.
#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

class RoutePlanner {
 public:
  // `nodes`: node positions (map frame); yaw unused.
  RoutePlanner(std::span<const Pose2d> nodes, double max_edge_m = 0.3);
  // Over the given edges (node index pairs, both directions, cost their length) instead: a map
  // the robot explored, whose edges are the ways it drove. The robot and the goal join the
  // route at their nearest node within `reach_m`.
  RoutePlanner(std::span<const Pose2d> nodes, std::span<const std::pair<int32_t, int32_t>> edges,
               double reach_m);

  // Writes the goal sequence to `out` (at most out.size(), the last slot always g*); returns how
  // many goals, 0 when there is no route (no node near either end, or the graph is cut).
  size_t Plan(const Pose2d& robot, const Pose2d& goal, double goal_spacing_m,
              std::span<Pose2d> out);
  // The node path of the last Plan (robot end first).
  std::span<const int32_t> last_path() const { return {path_.data(), path_len_}; }
  size_t edges() const { return heads_.size(); }

 private:
  int32_t Nearest(double x_m, double y_m, double max_m) const;
  void Build(const std::vector<std::vector<std::pair<int32_t, double>>>& adj);

  std::vector<Pose2d> nodes_;
  double reach_m_ = 1.0;
  std::vector<int32_t> offsets_, heads_;
  std::vector<double> costs_;
  std::vector<double> dist_;
  std::vector<int32_t> parent_;
  std::vector<std::pair<double, int32_t>> heap_;
  std::vector<int32_t> path_;
  size_t path_len_ = 0;
};

}  // namespace toponav::algorithms
