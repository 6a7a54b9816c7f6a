// The SLINK hierarchy of places (thesis sections 5.4-5.5, with the errata readings).
//
// Places are clustered by single linkage with the distance of eq. 5.4: the distance between the
// centroids of two places in one common frame, defined only for places joined by a transition
// edge. Single linkage merges in the order of the minimum spanning tree of that place graph
// (Kruskal). A new level is cut when the number of clusters has dropped to
// varsigma(|L^{i-1}|) (the thesis's |L|/5, |L|/3 or sqrt|L|), until one cluster per connected
// component is left. Level 0 is the places themselves.
//
// Adding a place needs only the old spanning tree plus the new place's edges (a new vertex can
// only replace tree edges by its own), so AddPlace re-runs Kruskal on n - 1 + degree edges; the
// clusters whose member set changed are reported per level, so only those need new internal
// costs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace toponav::algorithms {

enum class LevelCriterion { kFifth, kThird, kSqrt };

// The number of clusters the next level may have.
int32_t Varsigma(int32_t level_size, LevelCriterion criterion);

struct PlaceEdge {
  int32_t a = 0;
  int32_t b = 0;
  double distance = 0.0;
};

class SlinkHierarchy {
 public:
  struct Merge {
    double distance = 0.0;
    int32_t left = 0;  // cluster ids: places are 0..n-1, merge k creates cluster n + k
    int32_t right = 0;
  };

  SlinkHierarchy(int32_t num_places, std::vector<PlaceEdge> edges, LevelCriterion criterion);

  // Adds place `num_places()` with its edges to existing places. Returns, per level, the
  // clusters (at that level, new numbering) whose members changed.
  std::vector<std::vector<int32_t>> AddPlace(const std::vector<PlaceEdge>& edges);

  int32_t num_places() const { return num_places_; }
  int num_levels() const { return static_cast<int>(levels_.size()); }
  // levels()[i][place] = cluster of the place at level i (0..level_size(i)-1).
  const std::vector<std::vector<int32_t>>& levels() const { return levels_; }
  int32_t level_size(int i) const { return sizes_[static_cast<size_t>(i)]; }
  // The level's height h(L^i) in the dendrogram: the distance of the last merge below its cut
  // (0 for the places); the clusters of level i are the places joined by merges no higher.
  double level_height(int i) const { return heights_[static_cast<size_t>(i)]; }
  const std::vector<Merge>& merges() const { return merges_; }
  // The lowest level at which two places share a cluster (-1: never, different components).
  int CommonAncestorLevel(int32_t a, int32_t b) const;

 private:
  void Build();
  int32_t num_places_;
  std::vector<PlaceEdge> tree_;  // the current minimum spanning forest
  LevelCriterion criterion_;
  std::vector<Merge> merges_;
  std::vector<std::vector<int32_t>> levels_;
  std::vector<int32_t> sizes_;
  std::vector<double> heights_;
};

}  // namespace toponav::algorithms
