// `toponav gen-graph --nodes N [--seed S] --out STEM`: a COLD-like indoor graph (rooms off a
// corridor) as DIMACS STEM.gr, STEM.co and a place file STEM.places.txt.
#include <iostream>

#include "exec/app/cli/command.h"
#include "exec/app/datasets/dimacs.h"
#include "exec/app/datasets/indoor_graph.h"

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

}  // namespace

void AddGenGraphCommand(CLI::App& app, Commands* commands) {
  struct Options {
    int nodes = 1459;
    uint64_t seed = 1;
    std::string out = "indoor";
  };
  auto o = std::make_shared<Options>();
  CLI::App* gen = app.add_subcommand("gen-graph", "a COLD-like indoor graph in DIMACS files");
  gen->add_option("--nodes", o->nodes, "about this many nodes (the thesis's graph: 1459)");
  gen->add_option("--seed", o->seed, "seed");
  gen->add_option("--out", o->out, "output stem: STEM.gr, STEM.co, STEM.places.txt");
  commands->Add(gen, [o] { return GenGraph(o->nodes, o->seed, o->out); });
}

}  // namespace toponav::app::cli
