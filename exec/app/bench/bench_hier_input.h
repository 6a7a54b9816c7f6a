// `bench hier`'s inputs and its online growth (bench_hier.h): the graph and its queries, and
// the hierarchy grown place by place.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/topomap/slink_hierarchy.h"
#include "exec/app/bench/bench_hier.h"
#include "exec/app/datasets/place_graph.h"
#include "exec/status.h"

namespace toponav::app::bench {

struct HierQuery {
  int32_t s = 0, t = 0;
  double reference = -1.0;  // Moving AI optimal length, when known
};

// The benchmark's graph (generated, Moving AI or DIMACS) and its queries (.scen problems, a
// query file, or random pairs).
exec::Status LoadHierBenchInput(const HierBenchArgs& args, datasets::PlaceGraph* g,
                                std::vector<HierQuery>* queries);

// The map grown online, as a robot would learn it (algorithms/topomap/online_hierarchy.h): the
// places handed over one at a time in index order, each with its nodes (renumbered in that
// order) and its arcs to the places before it. Per place, the thread CPU time of
// OnlineHierarchy::Add, the ground graph's rebuild included. Then queries against a flat
// Dijkstra on the same graph check what was grown. Only on graphs with coordinates (eq. 5.4)
// of at most kMaxNodes nodes: every Add rebuilds the ground graph's arrays.
nlohmann::json OnlineGrowthJson(const datasets::PlaceGraph& g, algorithms::LevelCriterion criterion,
                                const std::vector<HierQuery>& queries);

}  // namespace toponav::app::bench
