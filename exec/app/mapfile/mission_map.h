// The map an explore mission saves: the explored nodes and edges (algorithms/exploration/
// explored_map.h, in the frame of the odometry at the mission's start), with the places, the
// place memory and the spatial SLINK levels built over them (algorithms/topomap/topo_map_build.h)
// with the config's places.* parameters.
#pragma once

#include "algorithms/exploration/explored_map.h"
#include "algorithms/topomap/topo_map.h"
#include "algorithms/topomap/topo_map_build.h"
#include "exec/app/config/config.h"

namespace toponav::app::mapfile {

algorithms::TopoBuildParams TopoBuildParamsFrom(const Config& config);

// `world_origin` (simulation only, may be null): the map frame in the world, for meters.
algorithms::TopoMap MissionMap(const algorithms::ExploredMap& explored, const Config& config,
                               const algorithms::Pose2d* world_origin);

}  // namespace toponav::app::mapfile
