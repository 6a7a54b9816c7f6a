// Recursive Hierarchical Path Search over the SLINK levels (thesis section 5.6, figures
// F.13-F.14 with the errata fixes).
//
// Every cluster of every level gets an interval internal cost [min, max]: the shortest paths
// inside the cluster between its transition nodes (nodes with an arc into or out of the
// cluster), min and max over distinct pairs. They are the multi-level overlay's cell cliques
// (for the places themselves, PlaceOverlay's intervals). A query
// finds the first common ancestor of the start and goal places, plans among its children with
// cost = arc between clusters + the lower end of each intermediate cluster's interval
// (optimistic, predecessor links), then refines level by level: at each lower level only the
// children of the clusters on the route above are entered. The place route at the bottom is
// refined on the ground by PlaceOverlay::RefineCost. Not exact; bench hier measures the gap.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/slink_hierarchy.h"

namespace toponav::algorithms {

class RecursiveHierarchicalSearch {
 public:
  // Takes the interval internal costs of every cluster from the overlay's cells.
  RecursiveHierarchicalSearch(PlaceOverlay* overlay, const SlinkHierarchy* hierarchy,
                              MultiLevelOverlay& cells);
  // Takes the clusters' arcs and intervals again (after a place was added).
  void Rebuild();

  // The place route after refining through every level (empty: no route).
  std::vector<int32_t> PlaceRoute(int32_t s, int32_t t) const;
  // The cost of the refined ground path (+inf: none). When the refinement finds no path
  // through the place route although one exists (a place whose nodes are not all connected
  // inside it), the exact search answers instead and fallbacks() counts it.
  double Cost(int32_t s, int32_t t);
  // The refined ground path itself, for `toponav route --method rhps` (PlaceOverlay::RefinePath
  // on PlaceRoute's places).
  HierPath Path(int32_t s, int32_t t) { return overlay_->RefinePath(s, t, PlaceRoute(s, t)); }
  int64_t fallbacks() const { return fallbacks_; }
  const PlaceInterval& interval(int level, int32_t cluster) const {
    return intervals_[static_cast<size_t>(level)][static_cast<size_t>(cluster)];
  }

 private:
  PlaceOverlay* overlay_;
  const SlinkHierarchy* h_;
  MultiLevelOverlay& cells_;
  int64_t fallbacks_ = 0;
  // Per level: cluster -> interval, cluster arcs (min arc cost between clusters).
  std::vector<std::vector<PlaceInterval>> intervals_;
  std::vector<ClusterArcs> arcs_;
  std::vector<std::vector<std::vector<int32_t>>> children_;  // [level][cluster] -> level - 1
  // The optimistic search of figure F.13 at one level, entering only `allowed` clusters.
  std::vector<int32_t> RouteAtLevel(int level, int32_t a, int32_t b,
                                    const std::vector<int32_t>& allowed) const;
  struct Workspace {
    RouteWorkspace route;
    std::vector<uint8_t> allowed;
  };
  mutable std::vector<Workspace> work_;  // per level; queries are not thread-safe
};

}  // namespace toponav::algorithms
