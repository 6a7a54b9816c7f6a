// The cost of walking a node list over a graph's arcs (the cheapest arc for each step; +inf
// when a step has no arc), to check that a search's path is real and costs what it claims.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "algorithms/topomap/graph.h"

namespace toponav::algorithms {

inline double WalkCost(const Graph& g, const std::vector<int32_t>& nodes) {
  double walked = 0;
  for (size_t i = 1; i < nodes.size(); ++i) {
    double best = INFINITY;
    for (int64_t a = g.begin(nodes[i - 1]); a < g.end(nodes[i - 1]); ++a) {
      if (g.head(a) == nodes[i]) best = std::min(best, g.cost(a));
    }
    walked += best;
  }
  return walked;
}

}  // namespace toponav::algorithms
