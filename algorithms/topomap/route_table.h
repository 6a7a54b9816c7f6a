// Routes over a map the robot learned, through its hierarchy (issue 14, item 5; thesis sections
// 5.2-5.7): the ground graph of the map's nodes and edges (cost: the edge's length, as the flat
// planner counts it), the learned places (appendix D) as the overlay's places, the spatial SLINK
// levels over them (eq. 5.4), and every route found by the exact multi-level search
// (multilevel_overlay.h) from every node to every other, kept as a next-hop table. The planner
// task then routes with lookups: Step allocates nothing and its time does not grow with the
// search. Built once, before the run (it allocates); maps up to max_nodes nodes (the table holds
// n^2 entries: 2000 nodes take 48 MB).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

class HierarchicalRouteTable {
 public:
  static constexpr size_t kDefaultMaxNodes = 2000;
  // `place_of[v]`: node v's learned place (0 .. places - 1). Not built (ok() false, why() says
  // why) with fewer than two nodes, a node without a place or more than max_nodes nodes.
  HierarchicalRouteTable(std::span<const Pose2d> nodes,
                         std::span<const std::pair<int32_t, int32_t>> edges,
                         std::span<const int32_t> place_of, size_t max_nodes = kDefaultMaxNodes);

  bool ok() const { return ok_; }
  const char* why() const { return why_; }
  // The route's cost from s to t (+inf: none).
  double Cost(int32_t s, int32_t t) const { return cost_[Index(s, t)]; }
  // The node after s on the route to t (t itself when adjacent; -1: none or s == t).
  int32_t Next(int32_t s, int32_t t) const { return next_[Index(s, t)]; }
  int32_t nodes() const { return n_; }
  int32_t places() const { return places_; }
  int levels() const { return levels_; }  // overlay levels above the ground

 private:
  size_t Index(int32_t s, int32_t t) const {
    return static_cast<size_t>(s) * static_cast<size_t>(n_) + static_cast<size_t>(t);
  }
  bool ok_ = false;
  const char* why_ = "not built";
  int32_t n_ = 0;
  int32_t places_ = 0;
  int levels_ = 0;
  std::vector<float> cost_;
  std::vector<int32_t> next_;
};

}  // namespace toponav::algorithms
