// Pictures of the hierarchical map, like thesis figures E.1-E.3: the SLINK dendrogram of the
// places (with the level cuts) and the place graph coloured by the clusters of level 1.
#pragma once

#include <string>

#include "algorithms/topomap/place_overlay.h"
#include "algorithms/topomap/slink_hierarchy.h"
#include "exec/app/datasets/place_graph.h"

namespace toponav::app::report {

bool WriteDendrogramPng(const std::string& path, const algorithms::SlinkHierarchy& h,
                        std::string* error);
bool WriteLevelsPng(const std::string& path, const datasets::PlaceGraph& g,
                    const algorithms::SlinkHierarchy& h,
                    const std::vector<algorithms::PlaceEdge>& edges, std::string* error);

}  // namespace toponav::app::report
