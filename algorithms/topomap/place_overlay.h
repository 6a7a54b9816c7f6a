// Places over the ground graph (thesis sections 5.2-5.3, 5.6) and the place-level search.
//
// Every ground node belongs to one place. A transition node of place P has an arc to or from a
// node of another place (section 5.2 (i)); internal nodes have none. For each place the overlay
// stores the shortest paths *inside P* between all pairs of its transition nodes (a clique), and
// P's interval internal cost [min, max] over distinct pairs (the thesis's rho_n).
//
// The exact search over these places and the SLINK levels above them is MultiLevelOverlay.
// PlaceLevelSearch(s, t): RHPS with the place level alone (no SLINK level above it; the
//   recursive search over every level is RecursiveHierarchicalSearch, rhps.h). The optimistic
//   search of figures F.13-F.14 at the place level, with the errata
//   fixes: Dijkstra over places with cost = arc cost between places + the lower end of the
//   intermediate places' internal intervals (predecessor links, not argmin rebuilding); then the
//   route is refined on the ground inside the places of the place route only. Not exact: its
//   gap to the exact search is measured by `toponav bench hier`. `lower_bound` is certified: the
//   cheapest place walk counting only the arcs between places (every s-t path pays at least that).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "algorithms/topomap/graph.h"
#include "algorithms/topomap/shortest_path.h"
#include "algorithms/topomap/slink_hierarchy.h"

namespace toponav::algorithms {

struct PlaceInterval {
  double min = 0.0;
  double max = 0.0;
};

// The optimistic search of figure F.13 on a small graph of places or clusters: Dijkstra with
// cost = arc + the lower end of each intermediate node's interval, predecessor links (errata).
// Only nodes with allowed[node] != 0 are entered (null: all). Empty when b is not reached. The
// workspace carries the labels between calls, so a call resets only what the last one touched.
using ClusterArcs = std::vector<std::vector<std::pair<int32_t, double>>>;
struct RouteWorkspace {
  std::vector<double> dist;
  std::vector<int32_t> pred;
  std::vector<int32_t> touched;
};
std::vector<int32_t> OptimisticRoute(const ClusterArcs& arcs,
                                     const std::vector<PlaceInterval>& intervals, int32_t a,
                                     int32_t b, const std::vector<uint8_t>* allowed,
                                     RouteWorkspace* ws);

struct HierPath {
  bool found = false;
  double cost = 0.0;         // true ground cost of `nodes`
  double lower_bound = 0.0;  // certified lower bound on the optimum (RefinePath)
  std::vector<int32_t> nodes;
  std::vector<int32_t> places;  // the place route that was refined
};

class PlaceOverlay {
 public:
  // place_of[v] in [0, num_places). Builds the cliques (one search inside the place per
  // transition node) and, when they fit in `table_bytes`, the border tables (one more search
  // per transition node on the reversed arcs, none when every arc has a reverse of equal
  // cost). Places num_active.. are not mapped yet (exploration adds them with AddPlace, in
  // order): their nodes are ignored until then. -1: all places are mapped.
  PlaceOverlay(const Graph& graph, std::vector<int32_t> place_of, int32_t num_places,
               size_t table_bytes = 0, int32_t num_active = -1);

  // Maps place `num_active()` (section 5.5, a new place): its transition nodes, cliques and
  // tables, and the new transition nodes its doors give its neighbours (only their new rows
  // and columns are searched). Returns the SLINK edges from it to the mapped places.
  std::vector<PlaceEdge> AddPlace();
  int32_t num_active() const { return num_active_; }
  // The graph given at construction (the same object) was rebuilt with more nodes, as when the
  // robot maps on: the old nodes keep their ids and their arcs among themselves, the new nodes
  // (num_nodes before .. after) are in `new_node_places` order, every one in a place not mapped
  // yet (>= num_active(), < num_places, which may grow), and `new_arcs` are the graph's new
  // arcs, each with a new node at one end. The new places are then mapped by AddPlace, in
  // order. Costs O(new nodes and arcs), not O(graph). False (nothing changed) when the sizes,
  // places or arcs break these rules, or with border tables (not kept up here).
  bool Grow(std::span<const int32_t> new_node_places, int32_t num_places,
            std::span<const Arc> new_arcs);

  // Distance tables between every node and its place's transition nodes (inside the place), in
  // transition_nodes() order; built when `table_bytes` at construction was enough for them
  // (1 or 2 tables of sum over places of size x transitions, float or double). With them the
  // ends of RHPS and of MultiLevelOverlay are lookups, without them ground searches inside the
  // end places.
  bool has_tables() const { return tables_; }
  double to_border(int32_t node, size_t i) const {
    return (symmetric_ ? from_border_ : to_border_)[Place(node)].Get(BorderIndex(node, i));
  }
  double from_border(int32_t node, size_t i) const {
    return from_border_[Place(node)].Get(BorderIndex(node, i));
  }
  HierPath PlaceLevelSearch(int32_t s, int32_t t) { return RefinePath(s, t, PlaceRoute(s, t)); }
  // The ground path inside the places of `places` (a place route from s's place to t's), with
  // the certified lower bound; the whole graph when the route's places do not connect s to t
  // (a place split inside). Not found when `places` is empty or there is no path at all.
  HierPath RefinePath(int32_t s, int32_t t, std::vector<int32_t> places);
  // PlaceLevelSearch's cost from the tables: the same place route, refined by a dynamic programme
  // over the transition nodes of consecutive places (inside distances + the arcs between them)
  // instead of a ground search. The route visits the places in order; the cost is that of a real
  // path. +inf when there is no place route.
  double PlaceLevelCost(int32_t s, int32_t t);
  // The refinement step alone: the cheapest path from s to t that visits `places` in order
  // (inside distances + the arcs between consecutive places; cliques in between, the tables or
  // a ground search at the ends).
  double RefineCost(int32_t s, int32_t t, const std::vector<int32_t>& places);
  // Dijkstra from `sources` (node, start distance; all in one place) over the arcs inside that
  // place, to t (-1: to all its nodes). The ground searches at the ends of RHPS and of
  // MultiLevelOverlay.
  PathResult PathInside(const std::vector<std::pair<int32_t, double>>& sources, int32_t t);
  const std::vector<std::pair<int32_t, double>>& place_arcs(int32_t place) const {
    return place_arcs_[static_cast<size_t>(place)];
  }
  const std::vector<int32_t>& place_of() const { return place_of_; }
  const Graph& graph() const { return g_; }
  // The place route of RHPS (interval minima, predecessor links); empty when none.
  std::vector<int32_t> PlaceRoute(int32_t s, int32_t t) const;
  // Place adjacency with the eq. 5.4 distance (centroids in the graph's frame; without
  // coordinates the cheapest arc between the places), the input of the SLINK hierarchy.
  std::vector<PlaceEdge> PlaceEdges() const;
  // With a hierarchy, RHPS plans inside the first common ancestor of the start and goal places
  // (section 5.6) instead of over all places.
  void SetHierarchy(const SlinkHierarchy* hierarchy) { hierarchy_ = hierarchy; }

  int32_t num_places() const { return num_places_; }
  // The place's clique: k x k distances inside it between its transition nodes (row = from).
  const std::vector<double>& clique(int32_t place) const {
    return clique_[static_cast<size_t>(place)];
  }
  const std::vector<int32_t>& members(int32_t place) const {
    return members_[static_cast<size_t>(place)];
  }
  int32_t index_in_place(int32_t node) const { return index_in_place_[static_cast<size_t>(node)]; }
  // A transition node's index in its place's transition_nodes() (-1: an internal node).
  int32_t local_index(int32_t node) const { return local_index_[static_cast<size_t>(node)]; }
  const PlaceInterval& interval(int32_t place) const {
    return intervals_[static_cast<size_t>(place)];
  }
  const std::vector<int32_t>& transition_nodes(int32_t place) const {
    return transition_[static_cast<size_t>(place)];
  }
  // The arcs from transition node `i` of `place` (transition_nodes() order) to the other mapped
  // places, in the graph's arc order: their heads and costs (kept as the places change, so an
  // update need not scan the graph's arcs again).
  std::span<const int32_t> cut_heads(int32_t place, size_t i) const {
    const PlaceCuts& c = cuts_[static_cast<size_t>(place)];
    return {c.head.data() + c.begin[i], c.head.data() + c.begin[i + 1]};
  }
  std::span<const double> cut_costs(int32_t place, size_t i) const {
    const PlaceCuts& c = cuts_[static_cast<size_t>(place)];
    return {c.cost.data() + c.begin[i], c.cost.data() + c.begin[i + 1]};
  }
  size_t memory_bytes() const;

 private:
  size_t Place(int32_t node) const {
    return static_cast<size_t>(place_of_[static_cast<size_t>(node)]);
  }
  // Border tables: per place a size x transitions block, row = the node's index in place.
  size_t BorderIndex(int32_t node, size_t i) const {
    return static_cast<size_t>(index_in_place_[static_cast<size_t>(node)]) *
               transition_[Place(node)].size() +
           i;
  }
  std::vector<int32_t> PlaceRouteIn(int32_t s, int32_t t, bool use_hierarchy) const;
  // Eq. 5.4: the centroid distance (without coordinates, the cheapest arc between them).
  double PlaceDistance(int32_t p, int32_t q) const;
  bool Active(int32_t place) const { return active_[static_cast<size_t>(place)] != 0; }
  // Sets a place's transition list (node order), local indices, place arcs and cut arcs.
  void SetTransitions(int32_t place, std::vector<int32_t> nodes);
  // Construction steps: every place's members (and centroids with coordinates); one pass over
  // the arcs (adjacency, single-precision exactness, which nodes are transition nodes).
  void IndexMembers();
  // The place's centroid from its members (eq. 5.4's point; with coordinates only).
  void SetCentroid(int32_t place);
  std::vector<uint8_t> ScanArcs();
  // Cliques, tables and interval of a place. Rows and columns of the nodes in `kept` (its
  // previous transition list) are copied from the previous clique and tables; the others are
  // searched (forward for rows, reversed for columns).
  void UpdatePlace(int32_t place, const std::vector<int32_t>& kept,
                   const std::vector<double>& kept_clique);

  const Graph& g_;
  std::vector<int32_t> place_of_;
  int32_t num_places_;
  int32_t num_active_;
  std::vector<uint8_t> active_;
  std::vector<std::vector<int32_t>> adjacent_;    // places sharing an arc, either direction
  std::vector<double> cx_, cy_;                   // place centroids (eq. 5.4)
  std::vector<std::vector<int32_t>> transition_;  // per place
  std::vector<int32_t> local_index_;              // node -> index in its place's transition list
  std::vector<std::vector<double>> clique_;       // per place, k x k
  std::vector<PlaceInterval> intervals_;
  // Place graph: min arc cost between adjacent mapped places.
  ClusterArcs place_arcs_;
  ShortestPathSearch search_;
  const SlinkHierarchy* hierarchy_ = nullptr;
  std::vector<uint8_t> allowed_;
  bool tables_ = false;
  bool single_ = false;  // tables in float (exact, see BorderTable)
  // Every arc has a reverse arc of the same cost: distances inside a place are symmetric, so
  // the reversed searches and the to_border table are not needed.
  bool symmetric_ = false;
  std::vector<int32_t> index_in_place_;        // node -> index among its place's nodes
  std::vector<std::vector<int32_t>> members_;  // per place
  // A node x transition-node distance table, held in float when that is exact (integer arc
  // costs whose sum inside every place stays below 2^24, as in DIMACS files), else in double.
  class BorderTable {
   public:
    void Reset(size_t entries, bool single) {
      single_ = single;
      f_.assign(single ? entries : 0, std::numeric_limits<float>::infinity());
      d_.assign(single ? 0 : entries, std::numeric_limits<double>::infinity());
    }
    void Set(size_t i, double v) {
      if (single_)
        f_[i] = static_cast<float>(v);
      else
        d_[i] = v;
    }
    double Get(size_t i) const { return single_ ? static_cast<double>(f_[i]) : d_[i]; }
    size_t size() const { return single_ ? f_.size() : d_.size(); }
    size_t bytes() const { return f_.size() * sizeof(float) + d_.size() * sizeof(double); }

   private:
    bool single_ = false;
    std::vector<float> f_;
    std::vector<double> d_;
  };
  std::vector<BorderTable> to_border_;    // per place: d(node -> transition node) inside it
  std::vector<BorderTable> from_border_;  // per place: d(transition node -> node) inside it
  // Arcs from a place's transition nodes to other mapped places (CSR over its transition
  // list): head node, head place, cost.
  struct PlaceCuts {
    std::vector<int32_t> begin;
    std::vector<int32_t> head, head_place;
    std::vector<double> cost;
    // Per neighbouring place, the transition indices with an arc to it (the exits towards it).
    std::vector<std::pair<int32_t, std::vector<int32_t>>> exits;
    const std::vector<int32_t>* ExitsTo(int32_t place) const {
      for (const auto& [q, list] : exits) {
        if (q == place) return &list;
      }
      return nullptr;
    }
  };
  std::vector<PlaceCuts> cuts_;
  mutable RouteWorkspace route_ws_;  // PlaceRoute's; queries are not thread-safe
  // Refinement workspace.
  std::vector<double> refine_label_, refine_through_, refine_next_;
};

}  // namespace toponav::algorithms
