// A directed graph in compact adjacency arrays (CSR), the ground level of the hierarchical map
// (thesis section 5.2): nodes with planar positions, arcs with non-negative costs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace toponav::algorithms {

struct Arc {
  int32_t from = 0;
  int32_t to = 0;
  double cost = 0.0;
};

class Graph {
 public:
  Graph() = default;
  // Builds the arrays from an arc list (any order). Node ids are 0..num_nodes-1.
  Graph(int32_t num_nodes, const std::vector<Arc>& arcs);
  // The same, in place: the arrays keep their storage (a graph rebuilt as it grows).
  void Assign(int32_t num_nodes, const std::vector<Arc>& arcs);

  int32_t num_nodes() const { return num_nodes_; }
  int64_t num_arcs() const { return static_cast<int64_t>(heads_.size()); }
  // Arcs leaving u are [begin(u), end(u)).
  int64_t begin(int32_t u) const { return offsets_[static_cast<size_t>(u)]; }
  int64_t end(int32_t u) const { return offsets_[static_cast<size_t>(u) + 1]; }
  int32_t head(int64_t arc) const { return heads_[static_cast<size_t>(arc)]; }
  double cost(int64_t arc) const { return costs_[static_cast<size_t>(arc)]; }

  // Planar positions (optional; needed for A* and place centroids).
  std::vector<double> x;
  std::vector<double> y;
  bool has_coordinates() const { return x.size() == static_cast<size_t>(num_nodes_); }

  size_t memory_bytes() const;

 private:
  int32_t num_nodes_ = 0;
  std::vector<int64_t> offsets_;
  std::vector<int32_t> heads_;
  std::vector<double> costs_;
};

// True when every arc has a reverse arc of the same cost (the graph is undirected).
bool HasEqualReverseArcs(const Graph& graph);

}  // namespace toponav::algorithms
