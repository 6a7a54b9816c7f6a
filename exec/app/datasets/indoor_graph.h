// A COLD-like indoor graph: a row of rooms off a corridor, the robot's path through each room
// sampled every few centimetres, arcs between nodes up to 0.2 m apart, places = rooms and
// corridor segments two rooms long. `target_nodes` sets the size (1459 for the thesis's graph).
#pragma once

#include <cstdint>

#include "exec/app/datasets/place_graph.h"

namespace toponav::app::datasets {

PlaceGraph GenerateIndoorGraph(int32_t target_nodes, uint64_t seed);

}  // namespace toponav::app::datasets
