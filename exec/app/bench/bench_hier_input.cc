#include "exec/app/bench/bench_hier_input.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "algorithms/topomap/online_hierarchy.h"
#include "algorithms/topomap/shortest_path.h"
#include "exec/app/datasets/dimacs.h"
#include "exec/app/datasets/indoor_graph.h"
#include "exec/app/datasets/movingai.h"
#include "exec/app/report/sample_stats.h"
#include "exec/clock.h"
#include "exec/rng.h"

namespace toponav::app::bench {

// The benchmark's graph (generated, Moving AI or DIMACS) and its queries (.scen problems, a
// query file, or random pairs).
exec::Status LoadHierBenchInput(const HierBenchArgs& args, datasets::PlaceGraph* g,
                                std::vector<HierQuery>* queries) {
  if (args.generate <= 0 && args.movingai.empty() && args.gr.empty()) {
    return exec::Status::Error(
        "bench hier: give --gr (with --co, --places), --movingai or --generate");
  }
  if (args.generate > 0) {
    *g = datasets::GenerateIndoorGraph(args.generate, args.seed);
  } else if (!args.movingai.empty()) {
    int width = 0;
    if (exec::Status s = datasets::LoadMovingAiGraph(args.movingai, args.movingai_block, g, &width);
        !s.ok())
      return s;
    std::ifstream in(args.scen);
    if (!in) return exec::Status::Error(args.scen + ": cannot read scenarios");
    std::string line;
    std::getline(in, line);  // "version 1"
    for (int no = 2; std::getline(in, line); ++no) {
      std::istringstream ls(line);
      int bucket = 0, w = 0, h = 0, sx = 0, sy = 0, gx = 0, gy = 0;
      std::string map;
      double optimal = 0;
      if (!(ls >> bucket >> map >> w >> h >> sx >> sy >> gx >> gy >> optimal)) continue;
      if (sx < 0 || sy < 0 || gx < 0 || gy < 0 || sx >= width || gx >= width ||
          static_cast<int64_t>(sy) * width + sx >= g->graph.num_nodes() ||
          static_cast<int64_t>(gy) * width + gx >= g->graph.num_nodes()) {
        return exec::Status::Error(args.scen + ":" + std::to_string(no) +
                                   ": start or goal outside the map");
      }
      queries->push_back({sy * width + sx, gy * width + gx, optimal});
    }
  } else if (exec::Status s = datasets::LoadDimacs(args.gr, args.co, args.places, g); !s.ok()) {
    return s;
  }
  if (!queries->empty()) return exec::Status::Ok();
  const int64_t n = g->graph.num_nodes();
  if (!args.queries.empty()) {
    std::ifstream in(args.queries);
    if (!in) return exec::Status::Error(args.queries + ": cannot read queries");
    std::string line;
    for (int no = 1; std::getline(in, line); ++no) {
      std::istringstream ls(line);
      int64_t u = 0, v = 0;
      if (!(ls >> u >> v) || u < 1 || v < 1 || u > n || v > n) {
        return exec::Status::Error(args.queries + ":" + std::to_string(no) +
                                   ": expected 'FROM TO' node ids");
      }
      queries->push_back({static_cast<int32_t>(u - 1), static_cast<int32_t>(v - 1)});
    }
    return exec::Status::Ok();
  }
  exec::Rng rng(args.seed);
  for (int i = 0; i < args.random; ++i) {
    queries->push_back({static_cast<int32_t>(rng.NextU64() % static_cast<uint64_t>(n)),
                        static_cast<int32_t>(rng.NextU64() % static_cast<uint64_t>(n))});
  }
  return exec::Status::Ok();
}

// The hierarchical map of a benchmark run: places, SLINK hierarchy, exact overlay, RHPS.

// The map grown online, as a robot would learn it (algorithms/topomap/online_hierarchy.h): the
// places handed over one at a time in index order, each with its nodes (renumbered in that
// order) and its arcs to the places before it. Per place, the thread CPU time of
// OnlineHierarchy::Add, the ground graph's rebuild included. Then queries against a flat
// Dijkstra on the same graph check what was grown. Only on graphs with coordinates (eq. 5.4)
// of at most kMaxNodes nodes: every Add rebuilds the ground graph's arrays.
nlohmann::json OnlineGrowthJson(const datasets::PlaceGraph& g, algorithms::LevelCriterion criterion,
                                const std::vector<HierQuery>& queries) {
  constexpr int32_t kMaxNodes = 50'000;
  const algorithms::Graph& graph = g.graph;
  if (!graph.has_coordinates() || graph.num_nodes() > kMaxNodes || g.num_places < 2)
    return {{"skipped", "needs coordinates and at most 50000 nodes"}};
  const auto n = static_cast<size_t>(graph.num_nodes());
  std::vector<std::vector<int32_t>> members(static_cast<size_t>(g.num_places));
  for (size_t v = 0; v < n; ++v)
    members[static_cast<size_t>(g.place_of[v])].push_back(static_cast<int32_t>(v));
  std::vector<int32_t> online_id(n, -1);
  int32_t next = 0;
  for (const auto& m : members) {
    for (int32_t v : m) online_id[static_cast<size_t>(v)] = next++;
  }
  // Each arc goes with the later of its two places.
  std::vector<std::vector<algorithms::Arc>> arcs_of(members.size());
  for (int32_t u = 0; u < graph.num_nodes(); ++u) {
    for (int64_t a = graph.begin(u); a < graph.end(u); ++a) {
      const int32_t v = graph.head(a);
      const int32_t step =
          std::max(g.place_of[static_cast<size_t>(u)], g.place_of[static_cast<size_t>(v)]);
      arcs_of[static_cast<size_t>(step)].push_back(
          {online_id[static_cast<size_t>(u)], online_id[static_cast<size_t>(v)], graph.cost(a)});
    }
  }
  algorithms::OnlineHierarchy online(criterion);
  std::vector<double> add_us;
  for (size_t p = 0; p < members.size(); ++p) {
    std::vector<algorithms::Pose2d> positions;
    for (int32_t v : members[p])
      positions.push_back({graph.x[static_cast<size_t>(v)], graph.y[static_cast<size_t>(v)], 0.0});
    const std::vector<int32_t> places(positions.size(), static_cast<int32_t>(p));
    const exec::Duration t0 = exec::ThreadCpuNow();
    const auto grew = online.Add(positions, places, arcs_of[p]);
    const double us = exec::ToMicroseconds(exec::ThreadCpuNow() - t0);
    if (grew == algorithms::OnlineHierarchy::Grew::kInPlace) add_us.push_back(us);
  }
  // The grown map's routes against a flat Dijkstra on the same graph (the first 200 queries).
  std::vector<std::pair<int32_t, int32_t>> pairs;
  for (size_t q = 0; q < queries.size() && q < 200; ++q) {
    pairs.push_back({online_id[static_cast<size_t>(queries[q].s)],
                     online_id[static_cast<size_t>(queries[q].t)]});
  }
  int64_t checked = 0;
  const double max_gap = algorithms::MaxGapToDijkstra(online, pairs, &checked);
  return {{"places_added_in_place", online.places_added_in_place()},
          {"rebuilds", online.rebuilds()},
          {"levels", online.levels()},
          {"add_place_us_p50", Quantile(add_us, 0.5)},
          {"add_place_us_p99", Quantile(add_us, 0.99)},
          {"add_place_us_max", Quantile(add_us, 1.0)},
          {"queries_checked", checked},
          {"max_gap_to_dijkstra", max_gap}};
}

}  // namespace toponav::app::bench
