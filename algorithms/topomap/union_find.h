// Disjoint sets over 0..n-1 with path halving: Kruskal's forest in the SLINK hierarchy, the
// place memory's dendrogram, a floor graph's connected components.
#pragma once

#include <cstdint>
#include <numeric>
#include <vector>

namespace toponav::algorithms {

struct UnionFind {
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int32_t Find(int32_t x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  }
  std::vector<int32_t> parent;  // a root's parent is itself; join two roots by setting one's
};

}  // namespace toponav::algorithms
