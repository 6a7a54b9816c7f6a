// `toponav gen-graph --nodes N [--seed S] --out STEM`: a COLD-like indoor graph (rooms off a
// corridor) as DIMACS STEM.gr, STEM.co and a place file STEM.places.txt.
// `toponav gen-graph --from-map M.yaml --labels L.json [--spacing-m S] [--max-arc-m A] --out
// STEM`: the same files for a real floor, its labelled rooms the places (floor_graph.h).
#include <iostream>

#include "exec/app/cli/command.h"
#include "exec/app/datasets/dimacs.h"
#include "exec/app/datasets/floor_graph.h"
#include "exec/app/datasets/floor_labels.h"
#include "exec/app/datasets/indoor_graph.h"
#include "hal/sim/world_loader.h"

namespace toponav::app::cli {
namespace {

using datasets::PlaceGraph;

int GenGraph(int nodes, uint64_t seed, const std::string& out_stem) {
  if (nodes < 100 || nodes > 20'000'000) {
    std::cerr << "gen-graph: --nodes must be in [100, 2e7]\n";
    return 2;
  }
  const PlaceGraph g = datasets::GenerateIndoorGraph(nodes, seed);
  if (exec::Status s = datasets::WriteDimacs(g, out_stem); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  std::cout << g.name << ": " << g.graph.num_nodes() << " nodes, " << g.graph.num_arcs()
            << " arcs, " << g.num_places << " places -> " << out_stem << ".gr, .co, .places.txt\n";
  return 0;
}

int GenFloorGraph(const std::string& map, const std::string& labels,
                  const datasets::FloorGraphParams& params, const std::string& out_stem) {
  hal::sim::World world;
  std::vector<algorithms::RoomPolygon> rooms;
  PlaceGraph g;
  exec::Status s = hal::sim::LoadWorld(map, 0.1, &world);
  if (s.ok()) s = datasets::LoadFloorLabels(labels, &rooms);
  const algorithms::RoomMap room_map(rooms);
  if (s.ok()) s = datasets::CheckRoomOverlaps(labels, room_map);
  if (s.ok()) s = datasets::BuildFloorGraph(world.grid, room_map, params, &g);
  if (s.ok()) s = datasets::WriteDimacs(g, out_stem);
  if (!s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  std::cout << g.name << ": " << g.graph.num_nodes() << " nodes, " << g.graph.num_arcs()
            << " arcs, " << g.num_places << " places -> " << out_stem << ".gr, .co, .places.txt\n";
  return 0;
}

}  // namespace

void AddGenGraphCommand(CLI::App& app, Commands* commands) {
  struct Options {
    int nodes = 1459;
    uint64_t seed = 1;
    std::string out = "indoor";
    std::string from_map, labels;
    datasets::FloorGraphParams floor;
  };
  auto o = std::make_shared<Options>();
  CLI::App* gen = app.add_subcommand("gen-graph", "a COLD-like indoor graph in DIMACS files");
  gen->add_option("--nodes", o->nodes, "about this many nodes (the thesis's graph: 1459)");
  gen->add_option("--seed", o->seed, "seed");
  gen->add_option("--out", o->out, "output stem: STEM.gr, STEM.co, STEM.places.txt");
  gen->add_option("--from-map", o->from_map, "a floor map (map_server YAML): its rooms' graph");
  gen->add_option("--labels", o->labels, "with --from-map: labels.json, the rooms (places)");
  gen->add_option("--spacing-m", o->floor.spacing_m, "with --from-map: lattice spacing (0.4)");
  gen->add_option("--max-arc-m", o->floor.max_arc_m, "with --from-map: longest arc (0.9)");
  commands->Add(gen, [o] {
    if (o->from_map.empty()) return GenGraph(o->nodes, o->seed, o->out);
    if (o->labels.empty()) {
      std::cerr << "gen-graph: --from-map needs --labels\n";
      return 2;
    }
    return GenFloorGraph(o->from_map, o->labels, o->floor, o->out);
  });
}

}  // namespace toponav::app::cli
