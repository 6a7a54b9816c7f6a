#include "algorithms/topomap/landmark_bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "algorithms/topomap/shortest_path.h"

namespace toponav::algorithms {
namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();
// A float is within 2^-24 (relative) of the double it rounds; 2^-23 leaves a margin.
constexpr double kFloatSlack = 1.0 / (1 << 23);

Graph Reversed(const Graph& graph) {
  std::vector<Arc> arcs;
  arcs.reserve(static_cast<size_t>(graph.num_arcs()));
  for (int32_t u = 0; u < graph.num_nodes(); ++u) {
    for (int64_t a = graph.begin(u); a < graph.end(u); ++a)
      arcs.push_back({graph.head(a), u, graph.cost(a)});
  }
  return Graph(graph.num_nodes(), arcs);
}

// d(s, t) >= a - b for the stored (rounded) a = d(., t) and b = d(., s); 0 when either is
// unknown (not reached).
double Difference(float a, float b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return 0.0;
  const double da = a, db = b;
  return da - db - kFloatSlack * (da + db);
}

}  // namespace

LandmarkBounds::LandmarkBounds(const Graph& graph, int count) {
  const auto n = static_cast<size_t>(graph.num_nodes());
  count_ = static_cast<int>(std::min<size_t>(static_cast<size_t>(std::max(count, 0)), n));
  if (count_ == 0) return;
  symmetric_ = HasEqualReverseArcs(graph);
  const auto k_count = static_cast<size_t>(count_);
  from_landmark_.assign(n * k_count, kInfF);
  if (!symmetric_) to_landmark_.assign(n * k_count, kInfF);
  ShortestPathSearch forward(graph);
  const Graph reversed = symmetric_ ? Graph() : Reversed(graph);
  std::optional<ShortestPathSearch> backward;
  if (!symmetric_) backward.emplace(reversed);
  // Farthest-first: min_dist[v] is v's distance from its nearest landmark so far (forward).
  std::vector<double> min_dist(n, std::numeric_limits<double>::infinity());
  int32_t next = 0;
  {
    const std::vector<double>& d = forward.DistancesFrom(0, SearchFilter{});
    double far = -1.0;
    for (size_t v = 0; v < n; ++v) {
      if (std::isfinite(d[v]) && d[v] > far) {
        far = d[v];
        next = static_cast<int32_t>(v);
      }
    }
  }
  for (size_t k = 0; k < k_count; ++k) {
    landmarks_.push_back(next);
    const std::vector<double>& d = forward.DistancesFrom(next, SearchFilter{});
    for (size_t v = 0; v < n; ++v) {
      from_landmark_[v * k_count + k] = static_cast<float>(d[v]);
      if (std::isfinite(d[v])) min_dist[v] = std::min(min_dist[v], d[v]);
    }
    if (backward) {
      const std::vector<double>& r = backward->DistancesFrom(next, SearchFilter{});
      for (size_t v = 0; v < n; ++v) to_landmark_[v * k_count + k] = static_cast<float>(r[v]);
    }
    // The next landmark: the reached node farthest from every landmark so far (a node the
    // landmarks did not reach at all, another component, is left to its own searches' zeros).
    double far = -1.0;
    for (size_t v = 0; v < n; ++v) {
      if (std::isfinite(min_dist[v]) && min_dist[v] > far) {
        far = min_dist[v];
        next = static_cast<int32_t>(v);
      }
    }
  }
}

double LandmarkBounds::LowerBound(int32_t s, int32_t t) const {
  if (count_ == 0 || s == t) return 0.0;
  const auto k_count = static_cast<size_t>(count_);
  const float* fs = &from_landmark_[static_cast<size_t>(s) * k_count];
  const float* ft = &from_landmark_[static_cast<size_t>(t) * k_count];
  double best = 0.0;
  if (symmetric_) {
    for (size_t k = 0; k < k_count; ++k)
      best = std::max({best, Difference(ft[k], fs[k]), Difference(fs[k], ft[k])});
    return best;
  }
  const float* bs = &to_landmark_[static_cast<size_t>(s) * k_count];
  const float* bt = &to_landmark_[static_cast<size_t>(t) * k_count];
  for (size_t k = 0; k < k_count; ++k)
    best = std::max({best, Difference(ft[k], fs[k]), Difference(bs[k], bt[k])});
  return best;
}

CostLowerBound::CostLowerBound(const Graph& graph, const LandmarkBounds* landmarks)
    : g_(graph), landmarks_(landmarks), scale_(LeastCostPerLength(graph)) {}

double CostLowerBound::operator()(int32_t s, int32_t t) const {
  double bound = landmarks_ != nullptr ? landmarks_->LowerBound(s, t) : 0.0;
  if (scale_ > 0.0) {
    const double dx = g_.x[static_cast<size_t>(s)] - g_.x[static_cast<size_t>(t)];
    const double dy = g_.y[static_cast<size_t>(s)] - g_.y[static_cast<size_t>(t)];
    // Lowered a little: the scale and the hypotenuse are each within an ulp.
    bound = std::max(bound, scale_ * std::hypot(dx, dy) * (1.0 - 1e-12));
  }
  return bound;
}

size_t LandmarkBounds::memory_bytes() const {
  return (from_landmark_.size() + to_landmark_.size()) * sizeof(float) +
         landmarks_.size() * sizeof(int32_t);
}

}  // namespace toponav::algorithms
