// Moving AI `.map` grids (../shared/data/README.md) as 8-connected graphs with octile costs and
// no corner cutting; node id = row * width + column for every cell, so ids match the `.scen`
// problems. Places: the connected pieces of free cells in each `block` x `block` square (a
// simple room segmentation for grids; blocked cells join their square's largest piece).
#pragma once

#include <string>

#include "exec/app/datasets/place_graph.h"
#include "exec/status.h"

namespace toponav::app::datasets {

exec::Status LoadMovingAiGraph(const std::string& map_path, int block, PlaceGraph* out,
                               int* width = nullptr);

}  // namespace toponav::app::datasets
