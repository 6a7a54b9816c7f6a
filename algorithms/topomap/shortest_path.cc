#include "algorithms/topomap/shortest_path.h"

#include <algorithm>
#include <cmath>

#include "algorithms/topomap/min_heap.h"

namespace toponav::algorithms {
namespace {

constexpr double kInf = kInfiniteCost;

}  // namespace

double LeastCostPerLength(const Graph& graph) {
  if (!graph.has_coordinates()) return 0.0;
  double k = kInf;
  for (int32_t u = 0; u < graph.num_nodes(); ++u) {
    for (int64_t a = graph.begin(u); a < graph.end(u); ++a) {
      const int32_t v = graph.head(a);
      const double len =
          std::hypot(graph.x[static_cast<size_t>(u)] - graph.x[static_cast<size_t>(v)],
                     graph.y[static_cast<size_t>(u)] - graph.y[static_cast<size_t>(v)]);
      if (len > 1e-12) k = std::min(k, graph.cost(a) / len);
    }
  }
  return std::isfinite(k) ? k : 0.0;
}

ShortestPathSearch::ShortestPathSearch(const Graph& graph)
    : g_(graph),
      dist_(static_cast<size_t>(graph.num_nodes()), kInf),
      parent_(static_cast<size_t>(graph.num_nodes()), -1),
      heuristic_scale_(-1.0) {}

void ShortestPathSearch::Resize() {
  Reset();
  dist_.resize(static_cast<size_t>(g_.num_nodes()), kInf);
  parent_.resize(static_cast<size_t>(g_.num_nodes()), -1);
  heuristic_scale_ = -1.0;
}

void ShortestPathSearch::Reset() {
  for (int32_t v : touched_) {
    dist_[static_cast<size_t>(v)] = kInf;
    parent_[static_cast<size_t>(v)] = -1;
  }
  touched_.clear();
}

PathResult ShortestPathSearch::Extract(int32_t s, int32_t t) const {
  PathResult r;
  if (!std::isfinite(dist_[static_cast<size_t>(t)])) return r;
  r.found = true;
  r.cost = dist_[static_cast<size_t>(t)];
  for (int32_t v = t; v != -1; v = v == s ? -1 : parent_[static_cast<size_t>(v)])
    r.nodes.push_back(v);
  std::reverse(r.nodes.begin(), r.nodes.end());
  return r;
}

PathResult ShortestPathSearch::Dijkstra(int32_t s, int32_t t, const Filter& filter) {
  return DijkstraFrom({{s, 0.0}}, t, filter);
}

PathResult ShortestPathSearch::DijkstraFrom(const std::vector<std::pair<int32_t, double>>& sources,
                                            int32_t t, const Filter& filter) {
  Reset();
  MinHeap heap;
  for (const auto& [s, d0] : sources) {
    if (!(d0 < dist_[static_cast<size_t>(s)])) continue;
    if (!std::isfinite(dist_[static_cast<size_t>(s)])) touched_.push_back(s);
    dist_[static_cast<size_t>(s)] = d0;
    heap.push({d0, s});
  }
  int64_t settled = 0;
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist_[static_cast<size_t>(u)]) continue;
    ++settled;
    if (u == t) break;
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const int32_t v = g_.head(a);
      if (!filter.Allows(v)) continue;
      const double nd = d + g_.cost(a);
      if (nd < dist_[static_cast<size_t>(v)]) {
        if (!std::isfinite(dist_[static_cast<size_t>(v)])) touched_.push_back(v);
        dist_[static_cast<size_t>(v)] = nd;
        parent_[static_cast<size_t>(v)] = u;
        heap.push({nd, v});
      }
    }
  }
  if (t < 0) return PathResult{};
  PathResult r;
  if (std::isfinite(dist_[static_cast<size_t>(t)])) {
    r.found = true;
    r.cost = dist_[static_cast<size_t>(t)];
    for (int32_t v = t; v != -1; v = parent_[static_cast<size_t>(v)]) r.nodes.push_back(v);
    std::reverse(r.nodes.begin(), r.nodes.end());
  }
  r.settled = settled;
  return r;
}

const std::vector<double>& ShortestPathSearch::DistancesFrom(int32_t s, const Filter& filter) {
  Dijkstra(s, -1, filter);
  return dist_;
}

PathResult ShortestPathSearch::AStar(int32_t s, int32_t t) {
  if (!g_.has_coordinates()) return Dijkstra(s, t);
  Reset();
  if (heuristic_scale_ < 0.0) heuristic_scale_ = LeastCostPerLength(g_);
  const double tx = g_.x[static_cast<size_t>(t)], ty = g_.y[static_cast<size_t>(t)];
  auto h = [&](int32_t v) {
    return heuristic_scale_ *
           std::hypot(g_.x[static_cast<size_t>(v)] - tx, g_.y[static_cast<size_t>(v)] - ty);
  };
  MinHeap heap;
  dist_[static_cast<size_t>(s)] = 0.0;
  touched_.push_back(s);
  heap.push({h(s), s});
  int64_t settled = 0;
  while (!heap.empty()) {
    const auto [f, u] = heap.top();
    heap.pop();
    const double du = dist_[static_cast<size_t>(u)];
    if (f > du + h(u) + 1e-12) continue;
    ++settled;
    if (u == t) break;
    for (int64_t a = g_.begin(u); a < g_.end(u); ++a) {
      const int32_t v = g_.head(a);
      const double nd = du + g_.cost(a);
      if (nd < dist_[static_cast<size_t>(v)]) {
        if (!std::isfinite(dist_[static_cast<size_t>(v)])) touched_.push_back(v);
        dist_[static_cast<size_t>(v)] = nd;
        parent_[static_cast<size_t>(v)] = u;
        heap.push({nd + h(v), v});
      }
    }
  }
  PathResult r = Extract(s, t);
  r.settled = settled;
  return r;
}

}  // namespace toponav::algorithms
