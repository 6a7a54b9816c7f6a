#include "algorithms/topomap/route_table.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/graph.h"
#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/slink_hierarchy.h"

namespace toponav::algorithms {

HierarchicalRouteTable::HierarchicalRouteTable(std::span<const Pose2d> nodes,
                                               std::span<const std::pair<int32_t, int32_t>> edges,
                                               std::span<const int32_t> place_of,
                                               size_t max_nodes) {
  const size_t n = nodes.size();
  if (n < 2 || place_of.size() != n) {
    why_ = "fewer than two nodes, or not one place per node";
    return;
  }
  if (n > max_nodes) {
    why_ = "more nodes than the route table holds";
    return;
  }
  int32_t places = 0;
  for (int32_t p : place_of) {
    if (p < 0) {
      why_ = "a node without a place";
      return;
    }
    places = std::max(places, p + 1);
  }
  std::vector<Arc> arcs;
  for (const auto& [a, b] : edges) {
    if (a < 0 || b < 0 || static_cast<size_t>(a) >= n || static_cast<size_t>(b) >= n) continue;
    const Pose2d &pa = nodes[static_cast<size_t>(a)], &pb = nodes[static_cast<size_t>(b)];
    const double len = std::hypot(pa.x_m - pb.x_m, pa.y_m - pb.y_m);
    arcs.push_back({a, b, len});
    arcs.push_back({b, a, len});
  }
  Graph graph(static_cast<int32_t>(n), arcs);
  for (const Pose2d& p : nodes) {
    graph.x.push_back(p.x_m);
    graph.y.push_back(p.y_m);
  }
  std::vector<int32_t> place_ids(place_of.begin(), place_of.end());
  PlaceOverlay overlay(graph, place_ids, places, size_t{64} << 20);
  const SlinkHierarchy slink(places, overlay.PlaceEdges(), LevelCriterion::kThird);
  overlay.SetHierarchy(&slink);
  MultiLevelOverlay exact(overlay, slink);
  n_ = static_cast<int32_t>(n);
  places_ = places;
  levels_ = exact.num_levels();
  cost_.assign(n * n, std::numeric_limits<float>::infinity());
  next_.assign(n * n, -1);
  for (int32_t s = 0; s < n_; ++s) {
    cost_[Index(s, s)] = 0.0f;
    for (int32_t t = 0; t < n_; ++t) {
      if (s == t) continue;
      const HierPath path = exact.Path(s, t);
      if (!path.found || path.nodes.size() < 2) continue;
      cost_[Index(s, t)] = static_cast<float>(path.cost);
      next_[Index(s, t)] = path.nodes[1];
    }
  }
  ok_ = true;
  why_ = "";
}

}  // namespace toponav::algorithms
