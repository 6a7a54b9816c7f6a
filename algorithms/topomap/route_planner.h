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
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/topomap/route_table.h"

namespace toponav::algorithms {

class RoutePlanner {
 public:
  // `nodes`: node positions (map frame); yaw unused.
  RoutePlanner(std::span<const Pose2d> nodes, double max_edge_m = 0.3);
  // Over the given edges (node index pairs, both directions, cost their length) instead: a map
  // the robot explored, whose nodes are metres apart and whose edges are ways it can drive. The
  // route leaves the robot for any node within `reach_m` and reaches the goal from any node
  // within `reach_m`, the one of least total length |robot - s| + path(s, t) + |t - g*|
  // (Dijkstra from every start node at once); the goals then follow every path node and lie
  // every goal_spacing_m along each edge (wider when the route would not fit the output), so
  // the robot keeps to the edges.
  RoutePlanner(std::span<const Pose2d> nodes, std::span<const std::pair<int32_t, int32_t>> edges,
               double reach_m);

  // With given edges: the legs from the robot to the route's first node and from its last node
  // to the goal are taken only where `clear(node, x, y)` says the straight way from the node to
  // (x, y) is free (for example by the node's own scan); where no node passes, any node in reach
  // does. Called from Plan; must not allocate.
  using LegCheck = std::function<bool(int32_t node, double x_m, double y_m)>;
  void SetLegCheck(LegCheck clear) { leg_clear_ = std::move(clear); }

  // With given edges: route through the map's hierarchy (route_table.h, built over the same
  // nodes and edges; must outlive the planner) instead of the flat Dijkstra. The legs are chosen
  // as above, the node path is the table's; the flat Dijkstra still runs beside it, and the
  // gap between the two routes' lengths is counted (the table's exact search makes it 0 up to
  // rounding: a check that the hierarchy routes what the flat search would).
  void SetRouteTable(const HierarchicalRouteTable* table) { table_ = table; }
  struct HierarchyStats {
    int64_t routes = 0;    // plans routed through the hierarchy
    double gap_sum = 0.0;  // (hierarchy - flat) / flat, over those plans
    double gap_max = 0.0;
  };
  const HierarchyStats& hierarchy_stats() const { return stats_; }

  // Writes the goal sequence to `out` (at most out.size(), the last slot always g*); returns how
  // many goals, 0 when there is no route (no node near either end, or the graph is cut).
  size_t Plan(const Pose2d& robot, const Pose2d& goal, double goal_spacing_m,
              std::span<Pose2d> out);
  // The node path of the last Plan (robot end first).
  std::span<const int32_t> last_path() const { return {path_.data(), path_len_}; }
  size_t edges() const { return heads_.size(); }

 private:
  int32_t Nearest(double x_m, double y_m, double max_m) const;
  size_t PlanOnEdges(const Pose2d& robot, const Pose2d& goal, double goal_spacing_m,
                     std::span<Pose2d> out);
  // Dijkstra from the seeded heap until it is empty, or `target` is settled (-1: never).
  bool Relax(int32_t target);
  // The route's start and goal nodes through the table, from the last plan's leg candidates
  // (-1 when none); *length gets robot -> s -> ... -> t -> goal.
  std::pair<int32_t, int32_t> TableEnds(double* length) const;
  // The nodes within reach_m_ of `at` with their distance and whether the leg is clear.
  struct Candidate {
    int32_t node = -1;
    double d = 0.0;
    bool clear = false;
  };
  size_t LegCandidates(const Pose2d& at, Candidate* out) const;
  std::vector<Candidate> starts_, goals_;  // sized to the nodes; the last plan's legs
  size_t starts_n_ = 0, goals_n_ = 0;
  // robot -> path_ -> goal.
  double PathLength(const Pose2d& robot, const Pose2d& goal) const;
  // path_ from the table's next hops, s first.
  void TraceTable(int32_t s, int32_t t);
  // path_ from the start back-pointers to `t`, start first.
  void TracePath(int32_t t);
  // The traced path as goals along robot -> path nodes -> goal (eq. 5.5); returns how many.
  size_t EmitGoals(const Pose2d& robot, const Pose2d& goal, double goal_spacing_m,
                   std::span<Pose2d> out) const;
  void Build(const std::vector<std::vector<std::pair<int32_t, double>>>& adj);

  std::vector<Pose2d> nodes_;
  double reach_m_ = 1.0;
  bool on_edges_ = false;  // built from given edges: PlanOnEdges
  LegCheck leg_clear_;
  const HierarchicalRouteTable* table_ = nullptr;
  HierarchyStats stats_;
  std::vector<int32_t> offsets_, heads_;
  std::vector<double> costs_;
  std::vector<double> dist_;
  std::vector<int32_t> parent_;
  std::vector<std::pair<double, int32_t>> heap_;
  std::vector<int32_t> path_;
  size_t path_len_ = 0;
};

}  // namespace toponav::algorithms
