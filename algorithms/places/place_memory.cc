#include "algorithms/places/place_memory.h"

#include "algorithms/places/feature_distance.h"
#include "algorithms/topomap/union_find.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace toponav::algorithms {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

PlaceMemory::PlaceMemory(const PlaceMemoryParams& params) : params_(params) {
  const size_t n = params_.max_places, d = static_cast<size_t>(std::max(0, params_.dims));
  means_.reserve(n * d);
  frames_.reserve(n);
  pi_.reserve(n);
  lambda_.reserve(n);
  m_.reserve(n);
  tree_.reserve(2 * n);
  cost_.reserve(2 * n);
}

std::span<const float> PlaceMemory::mean(int32_t place) const {
  const size_t d = static_cast<size_t>(params_.dims);
  return {means_.data() + static_cast<size_t>(place) * d, d};
}

double PlaceMemory::Distance(std::span<const float> a, size_t place) const {
  const size_t d = static_cast<size_t>(params_.dims);
  return FeatureDistance(a, std::span<const float>(means_.data() + place * d, d));
}

// Sibson's SLINK step: place n joins the pointer representation of places 0..n-1.
void PlaceMemory::Insert(size_t n) {
  pi_.push_back(static_cast<int32_t>(n));
  lambda_.push_back(kInf);
  m_.resize(n);
  const std::span<const float> x = mean(static_cast<int32_t>(n));
  for (size_t i = 0; i < n; ++i) m_[i] = Distance(x, i);
  for (size_t i = 0; i < n; ++i) {
    const size_t p = static_cast<size_t>(pi_[i]);
    if (lambda_[i] >= m_[i]) {
      if (p < n) m_[p] = std::min(m_[p], lambda_[i]);
      lambda_[i] = m_[i];
      pi_[i] = static_cast<int32_t>(n);
    } else if (p < n) {
      m_[p] = std::min(m_[p], m_[i]);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const size_t p = static_cast<size_t>(pi_[i]);
    if (lambda_[i] >= lambda_[p]) pi_[i] = static_cast<int32_t>(n);
  }
}

void PlaceMemory::RebuildPointers() {
  pi_.clear();
  lambda_.clear();
  for (size_t n = 0; n < frames_.size(); ++n) Insert(n);
}

void PlaceMemory::RebuildTree() {
  const size_t n = frames_.size();
  tree_.assign(n, Node{});
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return lambda_[a] < lambda_[b] || (lambda_[a] == lambda_[b] && a < b);
  });
  // Union-find over places; node_of[root] is the tree node of the root's cluster.
  UnionFind uf(n);
  std::vector<size_t> node_of(n);
  std::iota(node_of.begin(), node_of.end(), size_t{0});
  for (size_t i : order) {
    if (!std::isfinite(lambda_[i])) continue;
    const auto a = static_cast<size_t>(uf.Find(static_cast<int32_t>(i)));
    const auto b = static_cast<size_t>(uf.Find(pi_[i]));
    if (a == b) continue;
    tree_.push_back(
        {static_cast<int32_t>(node_of[a]), static_cast<int32_t>(node_of[b]), lambda_[i]});
    uf.parent[a] = static_cast<int32_t>(b);
    node_of[b] = tree_.size() - 1;
  }
}

Recognition PlaceMemory::Recognize(std::span<const float> x) const {
  Recognition r;
  if (x.size() != static_cast<size_t>(params_.dims) || tree_.empty()) return r;
  const size_t n = frames_.size();
  cost_.resize(tree_.size());
  for (size_t i = 0; i < n; ++i) cost_[i] = Distance(x, i);
  for (size_t k = n; k < tree_.size(); ++k) {
    cost_[k] = std::min(cost_[static_cast<size_t>(tree_[k].left)],
                        cost_[static_cast<size_t>(tree_[k].right)]);
  }
  // Descend level by level (eq. D.1) while the chosen child's cost stays within tau_r (D.2).
  int32_t node = root();
  while (true) {
    const Node& nd = tree_[static_cast<size_t>(node)];
    if (nd.left < 0) break;  // a leaf: recognized
    const int32_t best = cost_[static_cast<size_t>(nd.left)] <= cost_[static_cast<size_t>(nd.right)]
                             ? nd.left
                             : nd.right;
    ++r.levels;
    r.cost = cost_[static_cast<size_t>(best)];
    if (r.cost > params_.tau_r) return r;
    node = best;
  }
  r.cost = cost_[static_cast<size_t>(node)];
  if (r.cost <= params_.tau_r) r.place = node;
  return r;
}

int32_t PlaceMemory::Learn(std::span<const float> x, int frames) {
  if (x.size() != static_cast<size_t>(params_.dims) || frames_.size() >= params_.max_places)
    return -1;
  const size_t n = frames_.size();
  means_.insert(means_.end(), x.begin(), x.end());
  frames_.push_back(frames);
  Insert(n);
  RebuildTree();
  return static_cast<int32_t>(n);
}

void PlaceMemory::Update(int32_t place, std::span<const float> x, int frames) {
  if (place < 0 || static_cast<size_t>(place) >= frames_.size() ||
      x.size() != static_cast<size_t>(params_.dims) || frames <= 0) {
    return;
  }
  const size_t d = static_cast<size_t>(params_.dims);
  float* m = means_.data() + static_cast<size_t>(place) * d;
  const double old = frames_[static_cast<size_t>(place)], add = frames;
  for (size_t i = 0; i < d; ++i) m[i] = static_cast<float>((old * m[i] + add * x[i]) / (old + add));
  frames_[static_cast<size_t>(place)] += frames;
  RebuildPointers();
  RebuildTree();
}

}  // namespace toponav::algorithms
