#include "algorithms/topomap/graph.h"

namespace toponav::algorithms {

Graph::Graph(int32_t num_nodes, const std::vector<Arc>& arcs) { Assign(num_nodes, arcs); }

void Graph::Assign(int32_t num_nodes, const std::vector<Arc>& arcs) {
  num_nodes_ = num_nodes;
  offsets_.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (const Arc& a : arcs) ++offsets_[static_cast<size_t>(a.from) + 1];
  for (size_t i = 1; i < offsets_.size(); ++i) offsets_[i] += offsets_[i - 1];
  heads_.resize(arcs.size());
  costs_.resize(arcs.size());
  std::vector<int64_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const Arc& a : arcs) {
    const auto at = static_cast<size_t>(fill[static_cast<size_t>(a.from)]++);
    heads_[at] = a.to;
    costs_[at] = a.cost;
  }
}

bool HasEqualReverseArcs(const Graph& graph) {
  for (int32_t u = 0; u < graph.num_nodes(); ++u) {
    for (int64_t a = graph.begin(u); a < graph.end(u); ++a) {
      const int32_t v = graph.head(a);
      bool reverse = false;
      for (int64_t b = graph.begin(v); b < graph.end(v) && !reverse; ++b)
        reverse = graph.head(b) == u && graph.cost(b) == graph.cost(a);
      if (!reverse) return false;
    }
  }
  return true;
}

size_t Graph::memory_bytes() const {
  return offsets_.size() * sizeof(int64_t) + heads_.size() * sizeof(int32_t) +
         costs_.size() * sizeof(double) + (x.size() + y.size()) * sizeof(double);
}

}  // namespace toponav::algorithms
