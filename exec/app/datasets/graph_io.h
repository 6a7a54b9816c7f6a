// Graph files for path search (design.md, "Contracts"): the 9th DIMACS shortest-path challenge
// formats (`.gr`: "p sp N M", arcs "a U V W"; `.co`: "p aux sp co N", "v ID X Y"; ids from 1;
// "c" comment lines), a place file ("node_id place_id" per line, ids as in the .gr), and Moving
// AI `.map` grids as 8-connected graphs with octile costs and no corner cutting. Every error
// names the file and the line; negative costs, unknown node ids and malformed lines exit 2.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/topomap/graph.h"
#include "exec/status.h"

namespace toponav::app::datasets {

struct PlaceGraph {
  algorithms::Graph graph;
  std::vector<int32_t> place_of;  // dense place index per node
  int32_t num_places = 0;
  std::string name;
};

exec::Status LoadDimacs(const std::string& gr, const std::string& co, const std::string& places,
                        PlaceGraph* out);
// Places: the connected pieces of free cells in each `block` x `block` square (a simple room
// segmentation for grids; blocked cells join their square's largest piece).
exec::Status LoadMovingAiGraph(const std::string& map_path, int block, PlaceGraph* out,
                               int* width = nullptr);
exec::Status WriteDimacs(const PlaceGraph& g, const std::string& stem);

// A COLD-like indoor graph: a row of rooms off a corridor, the robot's path through each room
// sampled every few centimetres, arcs between nodes up to 0.2 m apart, places = rooms and
// corridor segments two rooms long. `target_nodes` sets the size (1459 for the thesis's graph).
PlaceGraph GenerateIndoorGraph(int32_t target_nodes, uint64_t seed);

}  // namespace toponav::app::datasets
