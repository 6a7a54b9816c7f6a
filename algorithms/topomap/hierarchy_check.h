// The hierarchy on a map the robot learned (issue 14, item 5): the ground graph of the map's
// nodes and edges, its places (appendix D) as the overlay's places (sections 5.2-5.3), and the
// spatial SLINK levels over them (eq. 5.4, sections 5.4-5.5). For every ordered pair of nodes it
// compares the exact multi-level search (MultiLevelOverlay) and the thesis's optimistic
// place-level search (PlaceOverlay::PlaceLevelSearch, figures F.13-F.14) with a flat Dijkstra on
// the same graph: the route costs the hierarchy would give the planner on the robot's own map.
// Allocates (builds the overlay): run it after a mission, never in a frame.
#pragma once

#include <cstdint>

#include "algorithms/topomap/slink_hierarchy.h"
#include "algorithms/topomap/topo_map.h"

namespace toponav::algorithms {

struct HierarchyCheck {
  bool ran = false;            // false: fewer than two nodes or places, or a node without a place
  int64_t pairs = 0;           // ordered node pairs with a route
  int levels = 0;              // overlay levels above the ground
  double exact_gap_max = 0.0;  // (exact - Dijkstra) / Dijkstra, max over pairs
  double optimistic_gap_mean = 0.0;  // the same for the place-level search
  double optimistic_gap_max = 0.0;
  int64_t optimistic_within_1pct = 0;  // pairs whose optimistic cost is within 1 %
};

// Pairs are taken over the first `max_nodes` nodes (all pairs of them).
HierarchyCheck CheckHierarchyRoutes(const TopoMap& map, LevelCriterion criterion,
                                    int32_t max_nodes = 200);

}  // namespace toponav::algorithms
