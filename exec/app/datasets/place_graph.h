// A ground graph with a place for every node: what the hierarchical route search is built on
// (the DIMACS files with a place file, Moving AI grids, the generated indoor graphs).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/topomap/graph.h"

namespace toponav::app::datasets {

struct PlaceGraph {
  algorithms::Graph graph;
  std::vector<int32_t> place_of;  // dense place index per node
  int32_t num_places = 0;
  std::string name;
};

}  // namespace toponav::app::datasets
