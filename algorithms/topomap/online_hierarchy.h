// The hierarchical map grown as the robot learns its places (issue 14, item 4; thesis sections
// 5.5 and F.9-F.12): a ground graph of map nodes and edges, the learned places over it, the
// spatial SLINK levels over the places (eq. 5.4) and the exact multi-level search over all of
// them (multilevel_overlay.h).
//
// Add hands over what the robot learned since the last call: new nodes (their positions and
// places) and new arcs (with their costs, kept as given: a later pose correction does not
// change a cost the cliques already hold; an edge driven both ways is two arcs). When every new
// node is in a new place and every new arc has a new node at one end, the hierarchy grows in place:
// PlaceOverlay::Grow, then per new place PlaceOverlay::AddPlace, SlinkHierarchy::AddPlace and
// MultiLevelOverlay::Update, which re-customizes only the cells whose members or transition nodes
// changed. Otherwise (a revisited place took new nodes, an arc closed a loop between old nodes)
// everything is built again. Both give the same routes: the exact search's cost is the optimum
// either way.
//
// Allocates: it runs beside the executive (the exploration task's worker), not in a frame.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/topomap/graph.h"
#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/slink_hierarchy.h"

namespace toponav::algorithms {

class OnlineHierarchy {
 public:
  enum class Grew : uint8_t { kNothing, kInPlace, kRebuilt, kRejected };

  explicit OnlineHierarchy(LevelCriterion criterion = LevelCriterion::kThird)
      : criterion_(criterion) {}

  // Appends nodes (`positions[i]`, `places[i]`: an existing place, or the next new one:
  // places() for the first, then on) and arcs between any nodes, old or new. kRejected, with
  // nothing changed, for a place id out of that order, an arc to a node that does not exist or
  // a negative or non-finite cost.
  Grew Add(std::span<const Pose2d> positions, std::span<const int32_t> places,
           std::span<const Arc> arcs);

  int32_t nodes() const { return static_cast<int32_t>(place_of_.size()); }
  int32_t places() const { return places_; }
  int levels() const { return exact_ ? exact_->num_levels() : 0; }
  const std::vector<int32_t>& place_of() const { return place_of_; }
  const Graph& graph() const { return graph_; }
  const SlinkHierarchy* slink() const { return slink_.get(); }
  // Places added in place, and full builds, so far.
  int64_t places_added_in_place() const { return added_in_place_; }
  int64_t rebuilds() const { return rebuilds_; }

  // The exact route through the hierarchy (+inf, not found: no route or no such node). Queries
  // share one workspace: not thread-safe, even though const.
  double Cost(int32_t s, int32_t t) const;
  HierPath Path(int32_t s, int32_t t) const;

 private:
  bool Valid(std::span<const int32_t> places, std::span<const Arc> arcs) const;
  bool GrowInPlace(std::span<const int32_t> places, std::span<const Arc> arcs);
  void Rebuild();

  LevelCriterion criterion_;
  std::vector<Arc> arcs_;  // every arc so far, the ground graph's input
  std::vector<int32_t> place_of_;
  int32_t places_ = 0;
  Graph graph_;  // its positions grow with the nodes; the overlay holds a reference to it
  std::unique_ptr<PlaceOverlay> overlay_;
  std::unique_ptr<SlinkHierarchy> slink_;
  std::unique_ptr<MultiLevelOverlay> exact_;
  int64_t added_in_place_ = 0;
  int64_t rebuilds_ = 0;
};

// The largest relative gap (cost - Dijkstra) / Dijkstra of the hierarchy's routes against a
// flat Dijkstra on its own ground graph, over the pairs given (those with no route skipped);
// *checked gets how many had one.
double MaxGapToDijkstra(const OnlineHierarchy& hierarchy,
                        std::span<const std::pair<int32_t, int32_t>> pairs, int64_t* checked);

}  // namespace toponav::algorithms
