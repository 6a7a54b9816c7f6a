#include "algorithms/topomap/hierarchy_check.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "algorithms/topomap/graph.h"
#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/shortest_path.h"
#include "algorithms/topomap/topo_map_build.h"

namespace toponav::algorithms {

HierarchyCheck CheckHierarchyRoutes(const TopoMap& map, LevelCriterion criterion,
                                    int32_t max_nodes) {
  HierarchyCheck check;
  const int32_t n = static_cast<int32_t>(map.nodes.size());
  const int32_t places = static_cast<int32_t>(map.places.size());
  if (n < 2 || places < 1) return check;
  std::vector<int32_t> place_of(static_cast<size_t>(n));
  for (int32_t v = 0; v < n; ++v) {
    place_of[static_cast<size_t>(v)] = map.nodes[static_cast<size_t>(v)].place;
    if (place_of[static_cast<size_t>(v)] < 0 || place_of[static_cast<size_t>(v)] >= places) {
      return check;
    }
  }
  std::vector<Arc> arcs;
  for (const TopoEdge& e : map.edges) {
    if (e.from >= static_cast<uint32_t>(n) || e.to >= static_cast<uint32_t>(n)) continue;
    if (!(e.cost_m >= 0.0) || !std::isfinite(e.cost_m)) continue;
    arcs.push_back({static_cast<int32_t>(e.from), static_cast<int32_t>(e.to), e.cost_m});
    arcs.push_back({static_cast<int32_t>(e.to), static_cast<int32_t>(e.from), e.cost_m});
  }
  const Graph graph(n, arcs);
  PlaceOverlay overlay(graph, place_of, places);
  const SlinkHierarchy slink(places, PlaceEdges(map), criterion);
  MultiLevelOverlay exact(overlay, slink);
  ShortestPathSearch flat(graph);
  check.ran = true;
  check.levels = exact.num_levels();
  const int32_t m = std::min(n, max_nodes);
  double gap_sum = 0.0;
  for (int32_t s = 0; s < m; ++s) {
    for (int32_t t = 0; t < m; ++t) {
      if (s == t) continue;
      const PathResult d = flat.Dijkstra(s, t);
      if (!d.found || d.cost <= 0.0) continue;
      ++check.pairs;
      const double e = exact.Cost(s, t);
      check.exact_gap_max = std::max(check.exact_gap_max, (e - d.cost) / d.cost);
      const HierPath o = overlay.PlaceLevelSearch(s, t);
      const double gap = o.found ? (o.cost - d.cost) / d.cost : 1.0;  // not found: 100 %
      gap_sum += gap;
      check.optimistic_gap_max = std::max(check.optimistic_gap_max, gap);
      if (gap <= 0.01) ++check.optimistic_within_1pct;
    }
  }
  if (check.pairs > 0) check.optimistic_gap_mean = gap_sum / static_cast<double>(check.pairs);
  return check;
}

}  // namespace toponav::algorithms
