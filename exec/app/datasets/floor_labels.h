// Floor datasets for place detection (../shared/data/README.md, "Floor plans"):
//   - labels.json: {"rooms": {NAME: {"outline": [[[x1, y1, 0], [x2, y2, 0]], ...]}}}, each room a
//     closed polygon given as segments in map metres. Refused, naming the room: a segment that is
//     not two points, an outline that does not close (segment i's end is not segment i+1's
//     start, within kOutlineJoinM: hand-drawn outlines miss by centimetres, the COLD ones by
//     2-8 cm, a gap is closed by the next segment's start; the error gives the gap), fewer than
//     three segments,
//     and two rooms sharing more than kMaxOverlapM2 (the hand-drawn outlines of neighbouring rooms
//     touch along walls; we allow that much; a doorway, DW, straddles the rooms it joins and may
//     overlap them).
//   - COLD topological node sequences (cold_topomaps/<building>/<sequence>/): nodes.dat (id,
//     place id, x, y, two further x y pairs, room class, timestamp, 8 triples of neighbour id,
//     edge length, direction) and rooms.dat (node id, room name). Refused with the line: a
//     malformed line, a duplicate id, a neighbour id that is not a node, a timestamp that is not a
//     finite time >= 0, a rooms.dat id that is not a node and a room name not in labels.json.
// The nodes come back sorted by timestamp (ties by id): the robot's path. The files themselves
// are not in time order (about half the lines of every shared sequence step back in time, and
// nodes made together share a timestamp), so a timestamp out of file order is not an error.
#pragma once

#include <string>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/geometry/room_map.h"
#include "exec/status.h"

namespace toponav::app::datasets {

inline constexpr double kMaxOverlapM2 = 0.5;
inline constexpr double kOutlineJoinM = 0.25;

// A doorway's label: the room class DW in the name's middle part ("1-DW-3").
inline bool IsDoorway(const std::string& room_name) {
  return room_name.find("-DW-") != std::string::npos;
}

exec::Status LoadFloorLabels(const std::string& path, std::vector<algorithms::RoomPolygon>* rooms);
// The rooms' map, checked for overlaps (the error names both rooms and the shared area).
exec::Status CheckRoomOverlaps(const std::string& path, const algorithms::RoomMap& map);

// Labels of another floor: refused when no free cell of `world` (sampled every 10 cm) lies in
// any room; the message names both files.
exec::Status CheckLabelsCoverWorld(const std::string& labels_path, const algorithms::RoomMap& map,
                                   const algorithms::OccupancyGrid& world,
                                   const std::string& world_name);

struct TopoNode {
  int id = 0;
  double x_m = 0.0, y_m = 0.0;
  double time_s = 0.0;
  std::string room_class;  // nodes.dat's (CR, PO, DW, UN, ...)
  std::string room;        // rooms.dat's name ("" when rooms.dat has none)
  int line = 0;            // in nodes.dat
};

// nodes.dat (and rooms.dat beside it, when present); room names are checked against `rooms`
// when it is not empty.
exec::Status LoadColdTopomap(const std::string& nodes_path,
                             const std::vector<algorithms::RoomPolygon>& rooms,
                             std::vector<TopoNode>* nodes);

}  // namespace toponav::app::datasets
