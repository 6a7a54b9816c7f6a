// The messages only the ROS bridge publishes, serialized by Debian's message headers:
// nav_msgs/OccupancyGrid (/map), visualization_msgs/MarkerArray (/toponav/topomap), the static
// transforms of the sensors (/tf_static), diagnostic_msgs/DiagnosticArray (/toponav/health) and
// rosgraph_msgs/Clock (/clock). bridge_messages.cc is compiled as C++17 (ROS 1 headers do not
// build as C++20); this header is plain C++.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/topomap/topo_map.h"
#include "exec/app/mapfile/occupancy_cells.h"

namespace toponav::app::bridge {

// /map from the explored map's occupancy (mapfile/map_tools.h).
void SerializeOccupancyGrid(const mapfile::OccupancyCells& grid, int64_t time_ns,
                            std::vector<uint8_t>* out);

// The topological map in "map": namespace "nodes" (spheres, coloured by place), "edges" (lines),
// "places" (each place's name at its centroid) and "levels" (per SLINK level, lines from each
// place to the first place of its cluster, raised 0.5 m per level).
void SerializeTopomap(const algorithms::TopoMap& map, int64_t time_ns, std::vector<uint8_t>* out);

// A child frame of base_link at a planar mounting pose.
struct Mount {
  std::string child;
  algorithms::Pose2d pose;
  double z_m = 0.0;
};
void SerializeStaticTf(const std::vector<Mount>& mounts, int64_t time_ns,
                       std::vector<uint8_t>* out);

// One diagnostic status: its name, level (0 OK, 1 WARN, 2 ERROR), message and key/value pairs.
struct Diagnostic {
  std::string name;
  uint8_t level = 0;
  std::string message;
  std::vector<std::pair<std::string, std::string>> values;
};
void SerializeDiagnostics(const std::vector<Diagnostic>& statuses, int64_t time_ns,
                          std::vector<uint8_t>* out);

void SerializeClock(int64_t time_ns, std::vector<uint8_t>* out);

}  // namespace toponav::app::bridge
