#include "exec/app/bench/bench_hier.h"
#include "exec/app/bench/bench_hier_input.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "algorithms/topomap/certified_search.h"
#include "algorithms/topomap/landmark_bounds.h"
#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/online_hierarchy.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/rhps.h"
#include "algorithms/topomap/shortest_path.h"
#include "exec/app/datasets/dimacs.h"
#include "exec/app/datasets/indoor_graph.h"
#include "exec/app/datasets/movingai.h"
#include "exec/app/report/hierarchy_png.h"
#include "exec/app/report/sample_stats.h"
#include "exec/app/session/session.h"
#include "exec/clock.h"
#include "exec/rng.h"

namespace toponav::app::bench {

using datasets::PlaceGraph;
using report::WriteDendrogramPng;
using report::WriteLevelsPng;

using Query = HierQuery;

namespace {

struct HierMap {
  std::unique_ptr<algorithms::PlaceOverlay> overlay;
  std::unique_ptr<algorithms::SlinkHierarchy> hierarchy;
  std::unique_ptr<algorithms::MultiLevelOverlay> cells;
  std::unique_ptr<algorithms::RecursiveHierarchicalSearch> rhps;
  std::unique_ptr<algorithms::LandmarkBounds> landmarks;
  std::unique_ptr<algorithms::CostLowerBound> bound;
  std::unique_ptr<algorithms::CertifiedSearch> certified;
  double landmarks_s = 0.0;  // building the landmark tables
};

// Landmarks for the certified search: 16, fewer where 16 Dijkstras over all arcs would take
// longer than the rest of the build (at least 4).
int LandmarkCount(const algorithms::Graph& graph, int requested) {
  if (requested >= 0) return requested;
  const double per_landmark = static_cast<double>(graph.num_arcs());
  return static_cast<int>(std::clamp(4e7 / std::max(1.0, per_landmark), 4.0, 16.0));
}

// The certified search over the completed map (after the last place was added).
void AddCertifiedSearch(const algorithms::Graph& graph, const HierBenchArgs& args, HierMap* m) {
  const exec::Duration t0 = exec::MonotonicNow();
  m->landmarks =
      std::make_unique<algorithms::LandmarkBounds>(graph, LandmarkCount(graph, args.landmarks));
  m->landmarks_s = exec::ToSeconds(exec::MonotonicNow() - t0);
  m->bound = std::make_unique<algorithms::CostLowerBound>(graph, m->landmarks.get());
  m->certified = std::make_unique<algorithms::CertifiedSearch>(
      m->rhps.get(), m->overlay.get(), m->cells.get(), m->bound.get(), args.factor);
}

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

algorithms::LevelCriterion CriterionFrom(const std::string& name) {
  return name == "fifth"  ? algorithms::LevelCriterion::kFifth
         : name == "sqrt" ? algorithms::LevelCriterion::kSqrt
                          : algorithms::LevelCriterion::kThird;
}

// The hierarchical map is built with every place but the last mapped, then the last place is
// added incrementally (section 5.5), as exploration adds places. The queries run on that
// incrementally completed map, so their gaps against Dijkstra also check the update. Small
// graphs repeat build and add 5 times (median).
struct BuildReport {
  double build_s = 0.0;
  AddPlaceTimes add_place;
  int64_t add_place_cells = 0;
};
HierMap BuildAndAddLastPlace(const PlaceGraph& g, algorithms::LevelCriterion criterion,
                             BuildReport* report) {
  const int32_t mapped_first = g.num_places >= 2 ? g.num_places - 1 : g.num_places;
  const int reps = g.graph.num_nodes() <= 200'000 && mapped_first < g.num_places ? 5 : 1;
  HierMap map;
  for (int rep = 0; rep < reps; ++rep) {
    const exec::Duration t_build = exec::MonotonicNow();
    map = BuildHierMap(g, mapped_first, criterion);
    if (rep == 0) report->build_s = exec::ToSeconds(exec::MonotonicNow() - t_build);
    if (mapped_first == g.num_places) break;
    AddLastPlace(&map, &report->add_place);
    report->add_place_cells = map.cells->last_customized();
  }
  return map;
}

// Per SLINK level: clusters, cut height, mean transition nodes per cell.
nlohmann::json LevelsJson(const algorithms::SlinkHierarchy& hierarchy,
                          const algorithms::MultiLevelOverlay& cells) {
  nlohmann::json sizes = nlohmann::json::array(), heights = nlohmann::json::array();
  nlohmann::json transition_mean = nlohmann::json::array();
  for (int l = 0; l < hierarchy.num_levels(); ++l) {
    sizes.push_back(hierarchy.level_size(l));
    heights.push_back(hierarchy.level_height(l));
    size_t total = 0;
    for (int32_t c = 0; c < cells.num_cells(l + 1); ++c)
      total += cells.TransitionNodes(l + 1, c).size();
    transition_mean.push_back(static_cast<double>(total) / std::max(1, cells.num_cells(l + 1)));
  }
  return {
      {"levels", sizes}, {"level_heights", heights}, {"transition_nodes_mean", transition_mean}};
}

struct Method {
  const char* name;
  std::vector<double> us;
  std::vector<double> cost;  // -1: no route
};

const Method& MethodNamed(const std::vector<Method>& methods, const std::string& name) {
  return *std::find_if(methods.begin(), methods.end(),
                       [&](const Method& m) { return name == m.name; });
}

// Times each method over all queries in turn (as route-planning papers time them), so one
// method's sweep over the whole graph does not evict another's tables between its queries.
std::vector<Method> TimeMethods(const std::vector<Query>& queries, HierMap* map,
                                const algorithms::Graph& graph, int64_t* exact_settled) {
  algorithms::ShortestPathSearch search(graph);
  std::vector<Method> methods = {{"rhps", {}, {}},
                                 {"certified", {}, {}},
                                 {"exact", {}, {}},
                                 {"dijkstra", {}, {}},
                                 {"astar", {}, {}}};
  const auto finite = [](double c) { return std::isfinite(c) ? c : -1.0; };
  for (Method& m : methods) {
    const std::string name = m.name;
    for (const Query& q : queries) {
      const exec::Duration t0 = exec::MonotonicNow();
      double cost = -1.0;
      if (name == "rhps") {
        cost = finite(map->rhps->Cost(q.s, q.t));
      } else if (name == "certified") {
        cost = finite(map->certified->Cost(q.s, q.t).cost);
      } else if (name == "exact") {
        cost = finite(map->cells->Cost(q.s, q.t));
        *exact_settled += map->cells->last_settled();
      } else {
        const algorithms::PathResult r =
            name == "dijkstra" ? search.Dijkstra(q.s, q.t) : search.AStar(q.s, q.t);
        cost = r.found ? r.cost : -1.0;
      }
      m.us.push_back(exec::ToMicroseconds(exec::MonotonicNow() - t0));
      m.cost.push_back(cost);
    }
  }
  return methods;
}

// Queries whose exact cost matches the Moving AI optimal length. Some .scen files carry lengths
// summed in single precision (arena2: up to 5e-4 off over a 100-step path, 4.8e-6 relative), so
// the match allows the larger of 1e-4 absolute and 1e-5 relative.
std::pair<int, int> ReferenceMatches(const std::vector<Query>& queries,
                                     const std::vector<double>& exact) {
  int matches = 0, total = 0;
  for (size_t i = 0; i < queries.size(); ++i) {
    if (queries[i].reference < 0) continue;
    ++total;
    if (exact[i] >= 0 &&
        std::abs(exact[i] - queries[i].reference) <= std::max(1e-4, 1e-5 * queries[i].reference))
      ++matches;
  }
  return {matches, total};
}

// Per method: query time and the gap relative to Dijkstra (the exact oracle), over the queries
// with a route.
nlohmann::json MethodsJson(const std::vector<Method>& methods, size_t queries) {
  nlohmann::json out = nlohmann::json::array();
  const std::vector<double>& reference = MethodNamed(methods, "dijkstra").cost;
  for (const Method& m : methods) {
    std::vector<double> gaps;
    int exact_count = 0, routed = 0;
    for (size_t i = 0; i < queries; ++i) {
      const double ref = reference[i];
      if (ref < 0) continue;
      ++routed;
      gaps.push_back(ref > 0 ? (m.cost[i] - ref) / ref : (m.cost[i] == ref ? 0.0 : 1.0));
      if (std::abs(m.cost[i] - ref) <= 1e-9 * std::max(1.0, ref)) ++exact_count;
    }
    out.push_back(
        {{"name", m.name},
         {"query_us_p50", Quantile(m.us, 0.5)},
         {"query_us_p99", Quantile(m.us, 0.99)},
         {"gap_mean", Mean(gaps)},
         {"gap_p99", Quantile(gaps, 0.99)},
         {"gap_max", gaps.empty() ? 0.0 : *std::max_element(gaps.begin(), gaps.end())},
         {"exact_fraction", routed == 0 ? 1.0 : static_cast<double>(exact_count) / routed}});
  }
  return out;
}

// Which step of the certified search answered, over the timed queries.
nlohmann::json CertifiedJson(const algorithms::CertifiedSearch& search,
                             const algorithms::LandmarkBounds& landmarks, double landmarks_s) {
  const algorithms::CertifiedCounts& c = search.counts();
  const double n = static_cast<double>(std::max<int64_t>(1, c.queries));
  return {{"factor", search.factor()},
          {"landmarks", landmarks.count()},
          {"landmarks_build_s", landmarks_s},
          {"landmarks_mb", static_cast<double>(landmarks.memory_bytes()) / 1e6},
          {"queries", c.queries},
          {"certified_rhps", c.certified_rhps},
          {"certified_refined", c.certified_refined},
          {"searched", c.searched},
          {"search_improved", c.search_improved},
          {"searched_fraction", static_cast<double>(c.searched) / n}};
}

void WritePictures(const std::string& dir, const PlaceGraph& g, const HierMap& map) {
  std::string error;
  if (!WriteDendrogramPng(dir + "/dendrogram.png", *map.hierarchy, &error) ||
      (g.graph.has_coordinates() && !WriteLevelsPng(dir + "/levels.png", g, *map.hierarchy,
                                                    map.overlay->PlaceEdges(), &error))) {
    std::cerr << error << "\n";
  }
}

double MegaBytes(long kb) { return static_cast<double>(kb) / 1024.0; }

}  // namespace

// Load, build (and add the last place), time every method on the same queries, report.
int BenchHierCommand(const HierBenchArgs& args) {
  PlaceGraph g;
  std::vector<Query> queries;
  const exec::Duration t_load = exec::MonotonicNow();
  if (exec::Status s = LoadHierBenchInput(args, &g, &queries); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  const double load_s = exec::ToSeconds(exec::MonotonicNow() - t_load);
  const double load_rss_mb = MegaBytes(PeakRssKb());
  BuildReport build;
  HierMap map = BuildAndAddLastPlace(g, CriterionFrom(args.criterion), &build);
  AddCertifiedSearch(g.graph, args, &map);
  const double build_rss_mb = MegaBytes(PeakRssKb());  // before the baselines
  int64_t total_cells = 0;
  for (int l = 2; l <= map.cells->num_levels(); ++l) total_cells += map.cells->num_cells(l);
  if (!args.png_dir.empty()) {
    std::error_code ec;  // a folder that cannot be made shows up as the PNG write error
    std::filesystem::create_directories(args.png_dir, ec);
    WritePictures(args.png_dir, g, map);
  }
  int64_t exact_settled = 0;
  const std::vector<Method> methods = TimeMethods(queries, &map, g.graph, &exact_settled);
  const auto [reference_matches, reference_total] =
      ReferenceMatches(queries, MethodNamed(methods, "exact").cost);
  const double n_queries = static_cast<double>(queries.size());
  nlohmann::json out = {
      {"graph", g.name},
      {"nodes", g.graph.num_nodes()},
      {"edges", g.graph.num_arcs()},
      {"places", g.num_places},
      {"queries", queries.size()},
      {"load_s", load_s},
      {"build_s", build.build_s},
      {"add_place_us", Quantile(build.add_place.total, 0.5)},
      {"add_place_parts_us",
       {{"place_cliques_and_tables", Quantile(build.add_place.place_cliques, 0.5)},
        {"slink", Quantile(build.add_place.slink, 0.5)},
        {"cells_and_rhps", Quantile(build.add_place.cells_and_rhps, 0.5)}}},
      {"add_place_cells_recustomized", build.add_place_cells},
      {"rhps_fallbacks", map.rhps->fallbacks()},
      {"certified", CertifiedJson(*map.certified, *map.landmarks, map.landmarks_s)},
      {"cells_above_places", total_cells},
      {"criterion", args.criterion},
      {"place_tables", map.overlay->has_tables()},
      {"exact_settled_mean",
       queries.empty() ? 0.0 : static_cast<double>(exact_settled) / n_queries},
      {"memory_mb", static_cast<double>(g.graph.memory_bytes() + map.overlay->memory_bytes() +
                                        map.cells->memory_bytes()) /
                        1e6},
      {"peak_rss_after_load_mb", load_rss_mb},
      {"peak_rss_after_build_mb", build_rss_mb},
      {"peak_rss_mb", MegaBytes(PeakRssKb())},
      {"methods", MethodsJson(methods, queries.size())}};
  out.update(LevelsJson(*map.hierarchy, *map.cells));
  out["online"] = OnlineGrowthJson(g, CriterionFrom(args.criterion), queries);
  if (reference_total > 0) {
    out["movingai_exact_matches"] = reference_matches;
    out["movingai_problems"] = reference_total;
  }
  std::cout << (args.json ? out.dump() : out.dump(2)) << "\n";
  return 0;
}

}  // namespace toponav::app::bench
