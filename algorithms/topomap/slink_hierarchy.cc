#include "algorithms/topomap/slink_hierarchy.h"

#include "algorithms/topomap/union_find.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <tuple>

namespace toponav::algorithms {

int32_t Varsigma(int32_t level_size, LevelCriterion criterion) {
  switch (criterion) {
    case LevelCriterion::kFifth:
      return std::max(1, level_size / 5);
    case LevelCriterion::kThird:
      return std::max(1, level_size / 3);
    case LevelCriterion::kSqrt:
      return std::max(1, static_cast<int32_t>(std::floor(std::sqrt(level_size))));
  }
  return 1;
}

SlinkHierarchy::SlinkHierarchy(int32_t num_places, std::vector<PlaceEdge> edges,
                               LevelCriterion criterion)
    : num_places_(num_places), tree_(std::move(edges)), criterion_(criterion) {
  Build();
}

void SlinkHierarchy::Build() {
  const auto n = static_cast<size_t>(num_places_);
  std::sort(tree_.begin(), tree_.end(), [](const PlaceEdge& x, const PlaceEdge& y) {
    return x.distance != y.distance ? x.distance < y.distance
                                    : std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  UnionFind uf(n);
  std::vector<int32_t> cluster_id(n);  // union-find root -> dendrogram cluster id
  std::iota(cluster_id.begin(), cluster_id.end(), 0);
  std::vector<PlaceEdge> forest;
  merges_.clear();
  levels_.assign(1, std::vector<int32_t>(n));
  std::iota(levels_[0].begin(), levels_[0].end(), 0);
  sizes_.assign(1, num_places_);
  heights_.assign(1, 0.0);
  double height = 0.0;
  int32_t clusters = num_places_;
  int32_t target = Varsigma(clusters, criterion_);
  auto cut = [&] {
    // The current partition as the next level, clusters numbered densely.
    std::vector<int32_t> level(n), dense(n, -1);
    int32_t k = 0;
    for (size_t p = 0; p < n; ++p) {
      const auto r = static_cast<size_t>(uf.Find(static_cast<int32_t>(p)));
      if (dense[r] < 0) dense[r] = k++;
      level[p] = dense[r];
    }
    levels_.push_back(level);
    sizes_.push_back(k);
    heights_.push_back(height);
  };
  for (const PlaceEdge& e : tree_) {
    const int32_t ra = uf.Find(e.a), rb = uf.Find(e.b);
    if (ra == rb) continue;
    forest.push_back(e);
    merges_.push_back(
        {e.distance, cluster_id[static_cast<size_t>(ra)], cluster_id[static_cast<size_t>(rb)]});
    uf.parent[static_cast<size_t>(rb)] = ra;
    height = e.distance;
    cluster_id[static_cast<size_t>(ra)] = num_places_ + static_cast<int32_t>(merges_.size()) - 1;
    --clusters;
    if (clusters <= target && clusters < sizes_.back()) {
      cut();
      target = Varsigma(clusters, criterion_);
      if (target == clusters) target = clusters - 1;  // always make progress towards the root
    }
  }
  if (sizes_.back() != clusters) cut();  // the top: one cluster per connected component
  tree_ = std::move(forest);
}

std::vector<std::vector<int32_t>> SlinkHierarchy::AddPlace(const std::vector<PlaceEdge>& edges) {
  const std::vector<std::vector<int32_t>> before = levels_;
  ++num_places_;
  tree_.insert(tree_.end(), edges.begin(), edges.end());
  Build();
  // Per level, the clusters whose member set differs from every cluster of the old level.
  std::vector<std::vector<int32_t>> changed(levels_.size());
  for (size_t l = 0; l < levels_.size(); ++l) {
    std::set<std::vector<int32_t>> old_sets;
    if (l < before.size()) {
      std::vector<std::vector<int32_t>> members;
      for (size_t p = 0; p < before[l].size(); ++p) {
        const auto c = static_cast<size_t>(before[l][p]);
        if (members.size() <= c) members.resize(c + 1);
        members[c].push_back(static_cast<int32_t>(p));
      }
      old_sets.insert(members.begin(), members.end());
    }
    std::vector<std::vector<int32_t>> members(static_cast<size_t>(sizes_[l]));
    for (size_t p = 0; p < levels_[l].size(); ++p) {
      members[static_cast<size_t>(levels_[l][p])].push_back(static_cast<int32_t>(p));
    }
    for (size_t c = 0; c < members.size(); ++c) {
      if (old_sets.count(members[c]) == 0) changed[l].push_back(static_cast<int32_t>(c));
    }
  }
  return changed;
}

int SlinkHierarchy::CommonAncestorLevel(int32_t a, int32_t b) const {
  for (size_t l = 0; l < levels_.size(); ++l) {
    if (levels_[l][static_cast<size_t>(a)] == levels_[l][static_cast<size_t>(b)])
      return static_cast<int>(l);
  }
  return -1;
}

}  // namespace toponav::algorithms
