// The command-line faces of the hierarchical route search: `toponav gen-graph`, `toponav route`
// and `toponav bench hier` (RHPS, the certified search,
// the exact overlay search, Dijkstra and A* in one run).
#pragma once

#include <cstdint>
#include <string>

namespace toponav::app::bench {

struct HierBenchArgs {
  std::string gr, co, places, queries;
  std::string movingai, scen;
  int movingai_block = 16;
  std::string criterion = "third";  // the level cut varsigma: fifth (|L|/5), third, sqrt
  int generate = 0;  // > 0: generate an indoor graph of this many nodes instead of reading one
  int random = 100;
  uint64_t seed = 1;
  bool json = false;
  std::string png_dir;   // non-empty: write dendrogram.png and levels.png there
  double factor = 1.05;  // the certified search's bound on route cost / optimum
  int landmarks = -1;    // the certified search's landmarks; -1: by graph size (16 down to 4)
};

int BenchHierCommand(const HierBenchArgs& args);

}  // namespace toponav::app::bench
