// A ground graph for the hierarchy (thesis chapter 5) on a real floor: nodes on a square lattice
// of `spacing_m` over the labelled rooms' free space where the robot's disk fits, arcs to every
// node within `max_arc_m` whose straight segment the disk can sweep, the places being the
// labelled rooms (each node in the room polygon that holds it). Doorways (DW) stay places of
// their own, as labels.json has them. Nodes outside every room (the SLAM maps' leaks through glass)
// are left out, and so is everything outside the largest connected component (the parts of a
// floor the robot cannot drive between). Coordinates and costs in millimetres, as the DIMACS
// files and the other graphs have them (place_graph.h).
#pragma once

#include <string>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/room_map.h"
#include "exec/app/datasets/place_graph.h"
#include "exec/status.h"

namespace toponav::app::datasets {

struct FloorGraphParams {
  double spacing_m = 0.4;
  double max_arc_m = 0.9;  // about 2.2 spacings: 16 arcs per node inside a room
  double robot_radius_m = 0.2;
};

exec::Status BuildFloorGraph(const algorithms::OccupancyGrid& world,
                             const algorithms::RoomMap& rooms, const FloorGraphParams& params,
                             PlaceGraph* out);

}  // namespace toponav::app::datasets
