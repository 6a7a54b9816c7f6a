// The place memory of the TSC model (thesis appendix D): recognition of a detected place by
// descending the memory's hierarchy (eqs. D.1-D.2), and learning of a new place by incremental
// single-link clustering (SLINK, Sibson 1973) in appearance space.
//
// Each learned place p holds the mean feature vector of its frames (M_p of them). The memory's
// hierarchy is the SLINK dendrogram of the places under the Euclidean distance of their means:
// kept in Sibson's pointer representation (pi, lambda), which one insertion updates in O(n d),
// and unfolded into a binary tree (leaves: places; internal nodes: the merges, by height).
//
// Recognition (D.1-D.2), our reading: at each node N the cost of a child N' is
//   g_N'(D) = min over places p under N' of |I_D - I_p|,
// the single-link distance of the detected place D to the cluster, consistent with the memory's
// own clustering. The descent takes the child of least cost (D.1) while that cost is <= tau_r
// (D.2); reaching a leaf recognizes its place, failing D.2 at any level recognizes nothing. With
// single-link costs the leaf reached is D's nearest place whenever it is within tau_r, so tau_r
// alone trades precision for recall (appendix D: lower tau_r, higher precision).
// A recognized place is updated: its mean takes in D's frames (weighted by frame counts) and the
// pointer representation is rebuilt over the n places (O(n^2 d), bounded by max_places).
// Learning inserts D as a new place. The thesis's own code left recognition out; this is ours.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct PlaceMemoryParams {
  int dims = 0;
  double tau_r = 0.08;      // recognition cost threshold (eq. D.2)
  size_t max_places = 512;  // Learn fails beyond this
};

// The config keys of PlaceMemoryParams (algorithms/param_table.h).
inline ParamRows<PlaceMemoryParams> PlaceMemoryParamRows() {
  static const ParamRow<PlaceMemoryParams> kRows[] = {
      {"places.tau_r", &PlaceMemoryParams::tau_r, 0.0, 1e6, "",
       "recognition cost threshold (eq. D.2)"},
      {"places.max_places", &PlaceMemoryParams::max_places, 1, 100000, "",
       "the place memory's capacity"},
  };
  return kRows;
}

struct Recognition {
  int32_t place = -1;                                     // the recognized place, -1 for none
  double cost = std::numeric_limits<double>::infinity();  // the leaf's (or failing level's) g
  int levels = 0;                                         // tree levels descended
};

class PlaceMemory {
 public:
  explicit PlaceMemory(const PlaceMemoryParams& params);

  Recognition Recognize(std::span<const float> mean) const;
  // A new place from a detected place's mean and frame count; its id, or -1 when full or the
  // length is wrong.
  int32_t Learn(std::span<const float> mean, int frames);
  // Recognized: the place's mean takes in `frames` more frames of mean `mean`.
  void Update(int32_t place, std::span<const float> mean, int frames);

  size_t size() const { return frames_.size(); }
  int dims() const { return params_.dims; }
  std::span<const float> mean(int32_t place) const;
  int frames(int32_t place) const { return frames_[static_cast<size_t>(place)]; }
  // The pointer representation: place i joins the cluster of pi(i) > i at height lambda(i)
  // (infinity for the last place).
  int32_t pi(int32_t i) const { return pi_[static_cast<size_t>(i)]; }
  double lambda(int32_t i) const { return lambda_[static_cast<size_t>(i)]; }
  // The dendrogram: node ids 0..n-1 are the places, n.. the merges in order of height.
  struct Node {
    int32_t left = -1, right = -1;  // children (-1 for a leaf)
    double height = 0.0;
  };
  const std::vector<Node>& tree() const { return tree_; }
  int32_t root() const { return tree_.empty() ? -1 : static_cast<int32_t>(tree_.size() - 1); }

 private:
  double Distance(std::span<const float> a, size_t place) const;
  void Insert(size_t n);  // SLINK step for place n (means_ already holds it)
  void RebuildPointers();
  void RebuildTree();

  PlaceMemoryParams params_;
  std::vector<float> means_;  // n * dims
  std::vector<int> frames_;
  std::vector<int32_t> pi_;
  std::vector<double> lambda_;
  std::vector<double> m_;  // SLINK scratch
  std::vector<Node> tree_;
  mutable std::vector<double> cost_;  // per tree node, for Recognize
};

}  // namespace toponav::algorithms
