// The map an explore mission saves: the explored nodes and edges (algorithms/exploration/
// explored_map.h, in the frame of the odometry at the mission's start), with the places, the
// place memory and the spatial SLINK levels built over them (algorithms/topomap/topo_map_build.h)
// with the config's places.* parameters.
#pragma once

#include <functional>
#include <vector>

#include "algorithms/exploration/explored_map.h"
#include "algorithms/localization/appearance.h"
#include "algorithms/localization/reference_map.h"
#include "algorithms/topomap/topo_map.h"
#include "algorithms/topomap/topo_map_build.h"
#include "exec/app/config/config.h"
#include "tasks/explore/explore_task.h"

namespace toponav::app::mapfile {

algorithms::TopoBuildParams TopoBuildParamsFrom(const Config& config);

// The explore task's map: its nodes (with each node's DFC when the camera ran; else no
// descriptor), its edges and visibility edges, and the places detected on its appearance stream
// (the frames it recorded every places.frame_spacing_m; without the camera, the nodes' scans).
// `world_origin` (simulation only, may be null): the map frame in the world, for meters.
// Where the map's places come from: those the robot learned as it explored (when the explore
// task learned them online and is finished), or those the recorded stream gives after the
// mission (also the fallback).
enum class MapPlaces { kLearnedOnline, kAfterMission };
algorithms::TopoMap MissionMap(const tasks::ExploreTask& explore, const Config& config,
                               const algorithms::Pose2d* world_origin,
                               MapPlaces places = MapPlaces::kLearnedOnline);

// A node's appearance in the file: the DFC coefficients a, b, c, d for m, n = 0..10 (484 values,
// appearance.h), from which the descriptor I and the heading follow.
inline constexpr size_t kDfcValues = algorithms::kDfcPan * algorithms::kDfcTilt * 4;
std::vector<float> DfcValues(const algorithms::Dfc& dfc);
// False when `values` is not kDfcValues long.
bool DfcFromValues(const std::vector<float>& values, algorithms::Dfc* dfc);

// Beyond the exploration tree: an edge between two nodes at most reach_m apart whose straight
// way is clear for the robot's disk (radius_m plus margin_m from every occupied or unseen cell of
// the nodes' own scans, MapScanGrid at cell_m), so that routes need not follow the order in which
// the places were explored. Returns how many edges were added.
size_t AddVisibilityEdges(algorithms::TopoMap* map, double radius_m, double reach_m,
                          double max_range_m, double cell_m = 0.05, double margin_m = 0.05);

// Localization's reference map from a map file's nodes (the DFC from each node's descriptor).
algorithms::ReferenceMap ReferenceMapFrom(const algorithms::TopoMap& map);

}  // namespace toponav::app::mapfile
