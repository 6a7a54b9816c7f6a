#include "exec/app/bench/bench_hier.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/rhps.h"
#include "algorithms/topomap/shortest_path.h"
#include "exec/app/bench/sample_stats.h"
#include "exec/app/datasets/graph_io.h"
#include "exec/app/report/hierarchy_png.h"
#include "exec/app/session/session.h"
#include "exec/clock.h"
#include "exec/rng.h"

namespace toponav::app::bench {

using datasets::PlaceGraph;
using report::WriteDendrogramPng;
using report::WriteLevelsPng;

namespace {

struct Query {
  int32_t s = 0, t = 0;
  double reference = -1.0;  // Moving AI optimal length, when known
};

}  // namespace

namespace {

// The benchmark's graph (generated, Moving AI or DIMACS) and its queries (.scen problems, a
// query file, or random pairs).
exec::Status LoadBenchInput(const HierBenchArgs& args, PlaceGraph* g, std::vector<Query>* queries) {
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
struct HierMap {
  std::unique_ptr<algorithms::PlaceOverlay> overlay;
  std::unique_ptr<algorithms::SlinkHierarchy> hierarchy;
  std::unique_ptr<algorithms::MultiLevelOverlay> cells;
  std::unique_ptr<algorithms::RecursiveHierarchicalSearch> rhps;
};

// Builds the map with places 0..mapped-1 mapped.
HierMap BuildHierMap(const PlaceGraph& g, int32_t mapped, algorithms::LevelCriterion criterion) {
  HierMap m;
  // The border tables turn both searches' ends into lookups; they are left out past 256 MB.
  m.overlay = std::make_unique<algorithms::PlaceOverlay>(g.graph, g.place_of, g.num_places,
                                                         size_t{256} << 20, mapped);
  m.hierarchy =
      std::make_unique<algorithms::SlinkHierarchy>(mapped, m.overlay->PlaceEdges(), criterion);
  m.overlay->SetHierarchy(m.hierarchy.get());
  m.cells = std::make_unique<algorithms::MultiLevelOverlay>(*m.overlay, *m.hierarchy, 2);
  m.rhps = std::make_unique<algorithms::RecursiveHierarchicalSearch>(m.overlay.get(),
                                                                     m.hierarchy.get(), *m.cells);
  return m;
}

// Microseconds per step of adding a place, one entry per repetition.
struct AddPlaceTimes {
  std::vector<double> total, place_cliques, slink, cells_and_rhps;
};

// Adds the next place: the place overlay maps it and the new doors of its neighbours, SLINK
// updates its spanning tree and reports the clusters that changed, the overlay re-customizes
// only those cells, RHPS takes the new intervals.
void AddLastPlace(HierMap* map, AddPlaceTimes* times) {
  auto us = [](exec::Duration from, exec::Duration to) { return exec::ToMicroseconds(to - from); };
  const exec::Duration t0 = exec::MonotonicNow();
  const std::vector<algorithms::PlaceEdge> edges = map->overlay->AddPlace();
  const exec::Duration t1 = exec::MonotonicNow();
  const std::vector<std::vector<int32_t>> changed = map->hierarchy->AddPlace(edges);
  const exec::Duration t2 = exec::MonotonicNow();
  map->cells->Update(changed);
  map->rhps->Rebuild();
  const exec::Duration t3 = exec::MonotonicNow();
  times->total.push_back(us(t0, t3));
  times->place_cliques.push_back(us(t0, t1));
  times->slink.push_back(us(t1, t2));
  times->cells_and_rhps.push_back(us(t2, t3));
}

}  // namespace

int BenchHierCommand(const HierBenchArgs& args) {
  PlaceGraph g;
  std::vector<Query> queries;
  const exec::Duration t_load = exec::MonotonicNow();
  if (exec::Status s = LoadBenchInput(args, &g, &queries); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  const double load_s = exec::ToSeconds(exec::MonotonicNow() - t_load);
  const double load_rss_mb = static_cast<double>(PeakRssKb()) / 1024.0;
  // The hierarchical map is built with every place but the last mapped, then the last place is
  // added incrementally (section 5.5), as exploration adds places. The queries run on that
  // incrementally completed map, so their gaps against Dijkstra also check the update. Small
  // graphs repeat build and add 5 times (median).
  const int32_t mapped_first = g.num_places >= 2 ? g.num_places - 1 : g.num_places;
  const algorithms::LevelCriterion criterion =
      args.criterion == "fifth"  ? algorithms::LevelCriterion::kFifth
      : args.criterion == "sqrt" ? algorithms::LevelCriterion::kSqrt
                                 : algorithms::LevelCriterion::kThird;
  const int reps = g.graph.num_nodes() <= 200'000 && mapped_first < g.num_places ? 5 : 1;
  HierMap map;
  double build_s = 0.0;
  AddPlaceTimes add_place;
  int64_t add_place_cells = 0, total_cells = 0;
  for (int rep = 0; rep < reps; ++rep) {
    const exec::Duration t_build = exec::MonotonicNow();
    map = BuildHierMap(g, mapped_first, criterion);
    if (rep == 0) build_s = exec::ToSeconds(exec::MonotonicNow() - t_build);
    if (mapped_first == g.num_places) break;
    AddLastPlace(&map, &add_place);
    add_place_cells = map.cells->last_customized();
  }
  const double build_rss_mb = static_cast<double>(PeakRssKb()) / 1024.0;  // before the baselines
  algorithms::PlaceOverlay& overlay = *map.overlay;
  const algorithms::SlinkHierarchy& hierarchy = *map.hierarchy;
  algorithms::MultiLevelOverlay& cells = *map.cells;
  algorithms::RecursiveHierarchicalSearch& rhps = *map.rhps;
  const bool tables = overlay.has_tables();
  const std::vector<algorithms::PlaceEdge> place_edges = overlay.PlaceEdges();
  for (int l = 2; l <= cells.num_levels(); ++l) total_cells += cells.num_cells(l);
  if (!args.png_dir.empty()) {
    std::string error;
    if (!WriteDendrogramPng(args.png_dir + "/dendrogram.png", hierarchy, &error) ||
        (g.graph.has_coordinates() &&
         !WriteLevelsPng(args.png_dir + "/levels.png", g, hierarchy, place_edges, &error))) {
      std::cerr << error << "\n";
    }
  }
  nlohmann::json level_sizes = nlohmann::json::array();
  nlohmann::json transition_mean = nlohmann::json::array();
  nlohmann::json level_heights = nlohmann::json::array();
  for (int l = 0; l < hierarchy.num_levels(); ++l) {
    level_sizes.push_back(hierarchy.level_size(l));
    level_heights.push_back(hierarchy.level_height(l));
    size_t total = 0;
    for (int32_t c = 0; c < cells.num_cells(l + 1); ++c)
      total += cells.TransitionNodes(l + 1, c).size();
    transition_mean.push_back(static_cast<double>(total) / std::max(1, cells.num_cells(l + 1)));
  }
  algorithms::ShortestPathSearch search(g.graph);

  struct Method {
    const char* name;
    std::vector<double> us;
    std::vector<double> cost;
  };
  std::vector<Method> methods = {
      {"rhps", {}, {}}, {"exact", {}, {}}, {"dijkstra", {}, {}}, {"astar", {}, {}}};
  int reference_matches = 0, reference_total = 0;
  int64_t exact_settled = 0;
  // Method by method over all queries (as route-planning papers time them), so one method's
  // sweep over the whole graph does not evict another's tables between its queries.
  for (Method& m : methods) {
    const std::string name = m.name;
    for (const Query& q : queries) {
      const exec::Duration t0 = exec::MonotonicNow();
      double cost = -1.0;
      if (name == "rhps") {
        const double c = rhps.Cost(q.s, q.t);
        cost = std::isfinite(c) ? c : -1.0;
      } else if (name == "exact") {
        const double c = cells.Cost(q.s, q.t);
        exact_settled += cells.last_settled();
        cost = std::isfinite(c) ? c : -1.0;
      } else if (name == "dijkstra") {
        const auto r = search.Dijkstra(q.s, q.t);
        cost = r.found ? r.cost : -1.0;
      } else {
        const auto r = search.AStar(q.s, q.t);
        cost = r.found ? r.cost : -1.0;
      }
      m.us.push_back(exec::ToMicroseconds(exec::MonotonicNow() - t0));
      m.cost.push_back(cost);
    }
  }
  for (size_t i = 0; i < queries.size(); ++i) {
    if (queries[i].reference < 0) continue;
    ++reference_total;
    const double exact = methods[1].cost[i];
    // Some .scen files carry lengths summed in single precision (arena2: up to 5e-4 off over
    // a 100-step path, 4.8e-6 relative), so the match allows the larger of 1e-4 absolute and
    // 1e-5 relative.
    if (exact >= 0 &&
        std::abs(exact - queries[i].reference) <= std::max(1e-4, 1e-5 * queries[i].reference))
      ++reference_matches;
  }
  // Gaps relative to Dijkstra (the exact oracle), over the queries with a route.
  nlohmann::json out_methods = nlohmann::json::array();
  for (const Method& m : methods) {
    std::vector<double> gaps;
    int exact_count = 0, routed = 0;
    for (size_t i = 0; i < queries.size(); ++i) {
      const double ref = methods[2].cost[i];
      if (ref < 0) continue;
      ++routed;
      const double gap = ref > 0 ? (m.cost[i] - ref) / ref : (m.cost[i] == ref ? 0.0 : 1.0);
      gaps.push_back(gap);
      if (std::abs(m.cost[i] - ref) <= 1e-9 * std::max(1.0, ref)) ++exact_count;
    }
    double mean = 0;
    for (double x : gaps) mean += x;
    out_methods.push_back(
        {{"name", m.name},
         {"query_us_p50", Quantile(m.us, 0.5)},
         {"query_us_p99", Quantile(m.us, 0.99)},
         {"gap_mean", gaps.empty() ? 0.0 : mean / static_cast<double>(gaps.size())},
         {"gap_p99", Quantile(gaps, 0.99)},
         {"gap_max", gaps.empty() ? 0.0 : *std::max_element(gaps.begin(), gaps.end())},
         {"exact_fraction", routed == 0 ? 1.0 : static_cast<double>(exact_count) / routed}});
  }
  nlohmann::json out = {
      {"graph", g.name},
      {"nodes", g.graph.num_nodes()},
      {"edges", g.graph.num_arcs()},
      {"places", g.num_places},
      {"queries", queries.size()},
      {"load_s", load_s},
      {"build_s", build_s},
      {"add_place_us", Quantile(add_place.total, 0.5)},
      {"add_place_parts_us",
       {{"place_cliques_and_tables", Quantile(add_place.place_cliques, 0.5)},
        {"slink", Quantile(add_place.slink, 0.5)},
        {"cells_and_rhps", Quantile(add_place.cells_and_rhps, 0.5)}}},
      {"add_place_cells_recustomized", add_place_cells},
      {"rhps_fallbacks", rhps.fallbacks()},
      {"cells_above_places", total_cells},
      {"levels", level_sizes},
      {"level_heights", level_heights},
      {"criterion", args.criterion},
      {"transition_nodes_mean", transition_mean},
      {"place_tables", tables},
      {"exact_settled_mean",
       queries.empty() ? 0.0
                       : static_cast<double>(exact_settled) / static_cast<double>(queries.size())},
      {"memory_mb",
       static_cast<double>(g.graph.memory_bytes() + overlay.memory_bytes() + cells.memory_bytes()) /
           1e6},
      {"peak_rss_after_load_mb", load_rss_mb},
      {"peak_rss_after_build_mb", build_rss_mb},
      {"peak_rss_mb", static_cast<double>(PeakRssKb()) / 1024.0},
      {"methods", out_methods}};
  if (reference_total > 0) {
    out["movingai_exact_matches"] = reference_matches;
    out["movingai_problems"] = reference_total;
  }
  std::cout << (args.json ? out.dump() : out.dump(2)) << "\n";
  return 0;
}

}  // namespace toponav::app::bench
