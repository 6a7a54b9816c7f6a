// Dijkstra and A* on the ground graph with a binary heap, the exact oracle of the hierarchical
// searches (issue "Hierarchical topological maps" item 4). A search object keeps its arrays
// between queries and resets only what a query touched, so a query costs O(touched log touched),
// not O(n).
//
// A* uses h(v) = k * |p(v) - p(t)| with k = the smallest cost / length ratio over all arcs, which
// never overestimates, so A* returns optimal paths too.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "algorithms/topomap/graph.h"

namespace toponav::algorithms {

struct PathResult {
  bool found = false;
  double cost = 0.0;
  std::vector<int32_t> nodes;  // s ... t
  int64_t settled = 0;         // nodes taken from the heap
};

// Only nodes whose cell (cell_of[v]) has allowed[cell] != 0 are entered; null: all nodes.
struct SearchFilter {
  const std::vector<int32_t>* cell_of = nullptr;
  const std::vector<uint8_t>* allowed = nullptr;
  bool Allows(int32_t v) const {
    return cell_of == nullptr ||
           (*allowed)[static_cast<size_t>((*cell_of)[static_cast<size_t>(v)])] != 0;
  }
};

// The least cost per unit of length over the arcs (0 without coordinates or positive lengths):
// every path from s to t costs at least this times |p(s) - p(t)|.
double LeastCostPerLength(const Graph& graph);

class ShortestPathSearch {
 public:
  explicit ShortestPathSearch(const Graph& graph);
  // After the graph (the same object) was rebuilt with more nodes: sizes the labels for them
  // (A*'s cost-per-length scale is found again at its next query).
  void Resize();

  using Filter = SearchFilter;

  PathResult Dijkstra(int32_t s, int32_t t, const SearchFilter& filter = SearchFilter{});
  // Dijkstra from several sources at given start distances (t = -1: no target).
  PathResult DijkstraFrom(const std::vector<std::pair<int32_t, double>>& sources, int32_t t,
                          const SearchFilter& filter = SearchFilter{});
  PathResult AStar(int32_t s, int32_t t);
  // Distances from s to every node the filter allows (those not reached are +inf), for clique
  // computations; returns the dist array (valid until the next query).
  const std::vector<double>& DistancesFrom(int32_t s, const Filter& filter);

  // The labels of the last search (+inf where it did not reach), valid until the next one.
  const std::vector<double>& distances() const { return dist_; }
  // A*'s cost per unit of straight-line length (found at the first A* query; -1 before).
  double heuristic_scale() const { return heuristic_scale_; }

 private:
  void Reset();
  PathResult Extract(int32_t s, int32_t t) const;
  const Graph& g_;
  std::vector<double> dist_;
  std::vector<int32_t> parent_;
  std::vector<int32_t> touched_;
  double heuristic_scale_ = -1.0;  // found at the first A* query (an O(arcs) pass)
};

}  // namespace toponav::algorithms
