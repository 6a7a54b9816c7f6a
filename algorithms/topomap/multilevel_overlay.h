// The exact route search over the SLINK levels: a multi-level overlay, in the manner of
// customizable route planning (Delling et al. 2011), whose nested partition is the thesis's
// hierarchy (sections 5.2-5.5) instead of a graph partitioner's.
//
// Cells: level 1 are the places, level l + 1 the clusters of SLINK level l. A transition node of a
// cell has an arc to or from a node outside it (the thesis's transition nodes, 5.2 (i)). Every
// cell stores its clique: the shortest distances *inside the cell* between all pairs of its
// transition nodes. Level 1 uses PlaceOverlay's place cliques; a cell of level l >= 2 is
// customized by a Dijkstra over the level l - 1 overlay restricted to the cell (its children's
// cliques plus the arcs between its children). The clique's minimum and maximum over distinct
// pairs are the cell's interval internal cost [min, max], which RHPS plans with.
//
// Query (exact): one Dijkstra in which a node v outside the places of s and t is scanned at its
// query level
//     l(v) = max { l : cell_l(v) contains neither s nor t },
// relaxing the clique row of v in cell_l(v) and the arcs that leave cell_l(v). The places of s
// and t are searched on the ground; with PlaceOverlay's tables the search instead starts from
// the start place's transition at d_in(s, a) and closes with d_in(b, t). A shortest path splits
// into pieces on the ground near s and t and maximal pieces inside cells of the query levels,
// whose costs the cliques hold exactly, so the returned cost is optimal. No interval bound or
// heuristic is involved. Scanning never takes a second step in the clique it arrived by (the
// triangle inequality makes it useless). Paths are unpacked cell by cell down to the ground.
//
// The queries and the update are not thread-safe (one workspace per object); customization
// runs `threads` cells at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "algorithms/topomap/landmark_bounds.h"
#include "algorithms/topomap/min_heap.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/shortest_path.h"
#include "algorithms/topomap/slink_hierarchy.h"

namespace toponav::algorithms {

class MultiLevelOverlay {
 public:
  // Customizes every cell above the places, `threads` cells at a time (1 or more).
  // Uses `places`' ground search for the ends of its queries (so queries are not const).
  MultiLevelOverlay(PlaceOverlay& places, const SlinkHierarchy& hierarchy, int threads = 1);

  // After PlaceOverlay::AddPlace and SlinkHierarchy::AddPlace (whose per-level report of the
  // clusters that changed is `changed`): re-customizes only those cells and the cells whose
  // transition nodes changed (figures F.9-F.12); every other cell keeps its clique.
  void Update(const std::vector<std::vector<int32_t>>& changed);
  int64_t last_customized() const { return customized_; }

  // The optimal cost from s to t (+inf: no route).
  double Cost(int32_t s, int32_t t);
  // The optimal path, unpacked to ground nodes.
  HierPath Path(int32_t s, int32_t t);
  // The same search as A* with the consistent lower bound `bound(v, t) <= d(v, t)` as potential,
  // stopped as soon as it certifies `upper` (the cost of a route known already, +inf: none) or a
  // route it found: at least 1/factor of the cost returned is a lower bound on the optimum.
  // Returns the better of `upper` and the best found, and that lower bound.
  struct Bounded {
    double cost = kInfiniteCost;
    double lower_bound = 0.0;
  };
  Bounded BoundedCost(int32_t s, int32_t t, const CostLowerBound& bound, double upper,
                      double factor);

  // Nodes the last query settled (ground and overlay).
  int64_t last_settled() const { return settled_; }
  // Overlay levels above the ground: 1 (places) .. num_levels().
  int num_levels() const { return static_cast<int>(cells_.size()); }
  int32_t num_cells(int level) const;
  // The interval internal cost of a cell (section 5.2): min and max of its clique over distinct
  // transition pairs with a finite distance; [0, 0] for a cell with fewer than two.
  PlaceInterval Interval(int level, int32_t cell) const;
  // The cell's transition as ground node ids.
  std::vector<int32_t> TransitionNodes(int level, int32_t cell) const;
  size_t memory_bytes() const;

 private:
  // Searches run over transition ids (tids, 0..K-1, the places' transition nodes in order); in
  // a query without tables the internal nodes of the start and goal places follow at K + i.
  struct Cell {
    std::vector<int32_t> transition;  // tids
    std::vector<double> clique;       // transition.size()^2, row = from (level >= 2 only)
    PlaceInterval interval;
  };
  // A search over the level `level - 1` overlay inside the level-`level` cell of its source.
  struct CellSearch {
    std::vector<double> dist;     // per tid
    std::vector<int32_t> parent;  // tid, -1 at the source
    std::vector<int8_t> via;      // level of the step into the node: 0 arc, l clique
    std::vector<int32_t> touched;
    IndexedMinHeap heap;
  };

  // What a rebuild after an update may reuse from the map before it.
  struct Previous {
    std::vector<std::vector<Cell>> cells;
    std::vector<int32_t> ancestors;
    std::vector<int32_t> tid_node;
    size_t levels = 0;
  };
  void Rebuild(const std::vector<std::vector<int32_t>>* changed);
  // Ancestors and transition ids (resetting the `previous` ones); returns the largest place's node
  // count.
  size_t NumberTransitions(const std::vector<int32_t>& previous);
  // The arcs between places (CSR per tid) and each tid's highest crossing level.
  std::vector<int8_t> BuildCuts();
  // Every level's cells and their transition nodes.
  void LayOutCells(const std::vector<int8_t>& transition_level);
  // The previous map's cell c of level l (whose place `rep` it holds), when its clique still
  // holds: the same transition nodes, in the same order. Null otherwise.
  Cell* Reusable(int l, size_t c, int32_t rep, Previous* old) const;
  void CustomizeLevel(int l, const std::vector<std::vector<int32_t>>* changed, Previous* old);
  int32_t CellOfPlace(int level, int32_t place) const {
    return ancestors_[static_cast<size_t>(place) * cells_.size() + static_cast<size_t>(level - 1)];
  }
  int32_t CellOfTid(int level, int32_t tid) const {
    return CellOfPlace(level, tid_place_[static_cast<size_t>(tid)]);
  }
  int32_t TransitionIndex(int level, int32_t tid) const {
    return transition_index_[static_cast<size_t>(tid) * cells_.size() +
                             static_cast<size_t>(level - 1)];
  }
  // Row i (from transition node i) of a cell's clique.
  const double* CliqueRow(int level, int32_t cell, int32_t i) const;
  void Customize(int level, int32_t cell, CellSearch* ws);
  void SearchInCell(int level, int32_t source, int32_t target, CellSearch* ws) const;
  int QueryLevel(int32_t place) const;
  // Query search ids <-> ground nodes.
  int32_t SearchId(int32_t node) const;
  int32_t NodeOf(int32_t id) const;
  // The query's Dijkstra; `close` is the search id the optimum was closed at (t, or with
  // tables a transition node of t's place, or -2 when the best path stays inside their place).
  // With `bound`: A* (keys dist + bound), stopped once factor * least key >= min(upper, best);
  // *lower gets the certified lower bound. Without: Dijkstra to the optimum.
  double Search(int32_t s, int32_t t, int32_t* close, const CostLowerBound* bound = nullptr,
                double upper = kInfiniteCost, double factor = 1.0, double* lower = nullptr);
  // The query's steps: reset the workspace and note s's and t's cells; seed the queue (with
  // tables, the start place's transition nodes and a path inside a shared place; the best cost
  // so far is returned); relax u's arcs, clique and cut arcs at its query level.
  void StartQuery(int32_t s, int32_t t);
  double Seed(int32_t s, int32_t t, int32_t* close);
  void Expand(int32_t u, double d, int level, int32_t pu);
  void Relax(int32_t from, int32_t to, double nd, int8_t via);
  void UnpackClique(int level, int32_t a, int32_t b, std::vector<int32_t>* out);  // tids
  void UnpackInPlace(int32_t a, int32_t b, std::vector<int32_t>* out);            // nodes

  PlaceOverlay& places_;
  const SlinkHierarchy& h_;
  const Graph& g_;
  int threads_ = 1;
  int64_t customized_ = 0;          // cells customized by the last build or update
  std::vector<int32_t> tid_;        // node -> tid (-1: internal node)
  std::vector<int32_t> tid_node_;   // tid -> node
  std::vector<int32_t> tid_place_;  // tid -> place
  // Arcs that leave a place, per tid (CSR), heads as tids, with the highest level whose cells
  // they cross; sorted by that level, highest first.
  std::vector<int64_t> cut_begin_;
  std::vector<int32_t> cut_head_;
  std::vector<double> cut_cost_;
  std::vector<int8_t> cut_level_;
  // cells_[l - 1][c] for overlay levels l = 1..L (level 1: boundaries only).
  std::vector<std::vector<Cell>> cells_;
  // transition_index_[tid * L + l - 1]: index in its level-l cell's transition, -1 when not on it.
  std::vector<int32_t> transition_index_;
  std::vector<int32_t> ancestors_;  // [place * L + l - 1]: the place's cell at level l
  CellSearch unpack_ws_;
  // Query workspace, per search id.
  std::vector<double> dist_;
  std::vector<double> key_;        // the heap's keys: dist_ + the A* potential (0 without one)
  std::vector<double> potential_;  // per search id, NaN until computed (A* queries)
  const CostLowerBound* bound_ = nullptr;
  int32_t bound_target_ = -1;
  std::vector<int32_t> parent_;
  std::vector<int8_t> via_;  // -1 seed (tables), 0 ground arc, l >= 1 clique of level l
  std::vector<int32_t> touched_;
  IndexedMinHeap heap_;
  std::vector<int32_t> query_cells_s_, query_cells_t_;
  int32_t query_ps_ = -1, query_pt_ = -1;
  int64_t settled_ = 0;
};

}  // namespace toponav::algorithms
