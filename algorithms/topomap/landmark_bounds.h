// Lower bounds on shortest-path costs from landmarks and the triangle inequality (ALT: Goldberg
// and Harrelson 2005), the certificate of the bounded hierarchical search (certified_search.h).
//
// For a landmark L and any nodes s, t the triangle inequality gives
//     d(s, t) >= d(L, t) - d(L, s)      (forward distances from L)
//     d(s, t) >= d(s, L) - d(t, L)      (backward distances to L)
// and the bound is the largest of these over the landmarks (0 when none says more). Landmarks
// are chosen farthest-first: each new one is the node whose nearest chosen landmark is farthest,
// which puts them at the ends of corridors and in the far corners of grids, where the bounds are
// tight for the queries that run towards or away from them. One Dijkstra per landmark (two on a
// graph whose arcs do not all have an equal-cost reverse).
//
// Distances are stored in single precision, node-major (a query reads two short rows). A float
// is within 2^-24 of the double it rounds, so each difference is lowered by 2^-23 of the sum of
// its terms: the bound stays certified.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "algorithms/topomap/graph.h"

namespace toponav::algorithms {

class LandmarkBounds {
 public:
  // `count` landmarks (fewer on a graph with fewer nodes); the first is the node farthest from
  // node 0. Deterministic.
  LandmarkBounds(const Graph& graph, int count);

  // A certified lower bound on the cost of every path from s to t (0 when nothing is known).
  double LowerBound(int32_t s, int32_t t) const;

  int count() const { return count_; }
  const std::vector<int32_t>& landmarks() const { return landmarks_; }
  bool symmetric() const { return symmetric_; }
  size_t memory_bytes() const;

 private:
  int count_ = 0;
  bool symmetric_ = true;
  std::vector<int32_t> landmarks_;
  std::vector<float> from_landmark_;  // [v * count + k] = d(L_k, v)
  std::vector<float> to_landmark_;    // [v * count + k] = d(v, L_k); empty when symmetric
};

// The lower bound the certified search and its bounded A* use: the landmark bound and, on a
// graph with coordinates, the straight-line bound k |p(s) - p(t)| with k the least cost per
// metre over the arcs (LeastCostPerLength, shortest_path.h; 0: none). Both are consistent
// (|bound(u, t) - bound(v, t)| <= d(u, v)), so A* with them as potentials stays correct.
class CostLowerBound {
 public:
  // `landmarks` may be null (the straight line alone).
  CostLowerBound(const Graph& graph, const LandmarkBounds* landmarks);
  double operator()(int32_t s, int32_t t) const;

 private:
  const Graph& g_;
  const LandmarkBounds* landmarks_;
  double scale_;
};

}  // namespace toponav::algorithms
