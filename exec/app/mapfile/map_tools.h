// What `toponav map` does with a map file (map_file.h): a summary for people, a picture, and an
// occupancy grid for map_server, RViz and other tools.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "algorithms/exploration/scan_grid.h"
#include "exec/app/mapfile/occupancy_cells.h"

#include "algorithms/geometry/room_map.h"
#include "algorithms/topomap/topo_map.h"
#include "exec/status.h"

namespace toponav::app::mapfile {

// Counts, extent, places and levels, one item per line.
std::string MapInfoText(const algorithms::TopoMap& map, const std::string& name);

// The nodes' scans (grey), edges, nodes coloured by place and the places' centroids, axes in
// metres; and beside it STEM_dendrogram.png (the spatial SLINK over the places) when the map has
// two places or more. `png` ends in .png.
// With `rooms` (in the map's frame: RoomsInMapFrame), their outlines and names are drawn under
// the nodes, so that the learned places can be read against the floor's rooms.
exec::Status WriteMapPng(const algorithms::TopoMap& map, const std::string& png,
                         const std::vector<algorithms::RoomPolygon>& rooms = {});
// A floor's labelled rooms (world frame, labels.json) in the map's frame, through the map's world
// origin; refused for a map without one (not from a simulated run).
exec::Status RoomsInMapFrame(const algorithms::TopoMap& map, const std::string& labels_path,
                             std::vector<algorithms::RoomPolygon>* rooms);

// The occupancy grid of the nodes' scans (each return's cell occupied, the cells along its ray
// free, open directions free out to max_range_m), covering every node's reach.
std::unique_ptr<algorithms::ScanGrid> MapScanGrid(const algorithms::TopoMap& map, double cell_m,
                                                  double max_range_m);

// The same grid cropped to the cells the scans reached (occupancy_cells.h).
exec::Status MapOccupancy(const algorithms::TopoMap& map, double cell_m, double max_range_m,
                          OccupancyCells* out);

// STEM.pgm and STEM.yaml (map_server's format: 0 occupied, 254 free, 205 unknown; origin at the
// lower-left corner) from the nodes' scans: each return's cell occupied, the cells along its ray
// free, open directions free out to max_range_m.
exec::Status ExportPgm(const algorithms::TopoMap& map, const std::string& stem, double cell_m,
                       double max_range_m);

}  // namespace toponav::app::mapfile
