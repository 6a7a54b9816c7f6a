// `toponav route --gr G.gr [--co G.co] [--places P.txt] --from U --to V [--method M] [--json]`:
// one route on a DIMACS graph with places. Methods: rhps (the thesis's recursive hierarchical
// path search over the SLINK levels, as `bench hier` names it), place-level (the same search
// with the place level alone), exact (the multi-level overlay) and dijkstra. Exit 1: no route.
#include <iostream>
#include <nlohmann/json.hpp>

#include "algorithms/topomap/multilevel_overlay.h"
#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/rhps.h"
#include "algorithms/topomap/shortest_path.h"
#include "exec/app/cli/command.h"
#include "exec/app/datasets/dimacs.h"

namespace toponav::app::cli {
namespace {

int Route(const std::string& gr, const std::string& co, const std::string& places, int64_t from,
          int64_t to, const std::string& method, bool json) {
  datasets::PlaceGraph g;
  if (exec::Status s = datasets::LoadDimacs(gr, co, places, &g); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  const int64_t n = g.graph.num_nodes();
  if (from < 1 || from > n || to < 1 || to > n) {
    std::cerr << "route: --from and --to must be node ids in 1.." << n << " of " << gr << "\n";
    return 2;
  }
  const auto s = static_cast<int32_t>(from - 1), t = static_cast<int32_t>(to - 1);
  algorithms::HierPath path;
  if (method == "dijkstra") {
    algorithms::ShortestPathSearch search(g.graph);
    const algorithms::PathResult r = search.Dijkstra(s, t);
    path.found = r.found;
    path.cost = r.cost;
    path.nodes = r.nodes;
  } else {
    algorithms::PlaceOverlay overlay(g.graph, g.place_of, g.num_places);
    const algorithms::SlinkHierarchy hierarchy(g.num_places, overlay.PlaceEdges(),
                                               algorithms::LevelCriterion::kThird);
    overlay.SetHierarchy(&hierarchy);
    algorithms::MultiLevelOverlay cells(overlay, hierarchy);
    if (method == "exact") {
      path = cells.Path(s, t);
    } else if (method == "rhps") {
      algorithms::RecursiveHierarchicalSearch rhps(&overlay, &hierarchy, cells);
      path = rhps.Path(s, t);
    } else {
      path = overlay.PlaceLevelSearch(s, t);
    }
  }
  if (!path.found) {
    std::cerr << "no route from " << from << " to " << to << "\n";
    return 1;
  }
  const bool hierarchical = method == "rhps" || method == "place-level";
  nlohmann::json nodes = nlohmann::json::array();
  for (int32_t v : path.nodes) nodes.push_back(v + 1);
  if (json) {
    nlohmann::json out{{"method", method}, {"cost", path.cost}, {"nodes", nodes}};
    // The RHPS searches also report the bound the place graph certifies (every path costs at
    // least that).
    if (hierarchical) out["lower_bound"] = path.lower_bound;
    std::cout << out.dump() << "\n";
  } else {
    std::cout << "cost " << path.cost << "\nnodes " << nodes.dump() << "\n";
    if (hierarchical) std::cout << "lower_bound " << path.lower_bound << "\n";
  }
  return 0;
}

}  // namespace

void AddRouteCommand(CLI::App& app, Commands* commands) {
  struct Options {
    std::string gr, co, places, method = "rhps";
    int64_t from = 0, to = 0;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* route = app.add_subcommand("route", "one route on a DIMACS graph with places");
  route->add_option("--gr", o->gr, "DIMACS .gr")->required();
  route->add_option("--co", o->co, "DIMACS .co");
  route->add_option("--places", o->places, "place file");
  route->add_option("--from", o->from, "start node id")->required();
  route->add_option("--to", o->to, "goal node id")->required();
  route->add_option("--method", o->method, "rhps (default), place-level, exact or dijkstra")
      ->check(CLI::IsMember({"rhps", "place-level", "exact", "dijkstra"}));
  route->add_flag("--json", o->json, "JSON output");
  commands->Add(route,
                [o] { return Route(o->gr, o->co, o->places, o->from, o->to, o->method, o->json); });
}

}  // namespace toponav::app::cli
