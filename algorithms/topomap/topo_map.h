// The robot's own topological map, as a mission leaves it and the next one loads it: the nodes of
// exploration (thesis section 3.3: vantage points with their pose estimate, 360 degree scan and
// appearance descriptor; the reference map of chapter 4), the edges with relative odometry and
// cost, the places (appendix D: runs of nodes that share an appearance, recognized or learned
// in the place memory), the place memory (its SLINK pointer representation in appearance space)
// and the spatial SLINK levels over the places (sections 5.4-5.5). Plain data: map_file.h
// reads and writes it, map_build.h makes it from an explored map.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

struct TopoNode {
  Pose2d pose;                    // map frame
  std::vector<float> xs, ys;      // laser returns in the node's frame (m)
  std::vector<float> descriptor;  // appearance (place features, place_features.h); may be empty
  int32_t place = -1;             // index into TopoMap::places, -1 for none
};

struct TopoEdge {
  uint32_t from = 0, to = 0;
  Pose2d relative;  // `to` in the frame of `from`
  double cost_m = 0.0;
};

struct TopoPlace {
  double centroid_x_m = 0.0, centroid_y_m = 0.0;  // mean of its nodes' positions, map frame
  uint32_t nodes = 0;                             // how many nodes belong to it
  int32_t memory = -1;  // its entry in the place memory (places recognized as one share it)
};

// The place memory (place_memory.h): per learned entry its mean feature vector and frame count,
// and the SLINK pointer representation (pi, lambda; lambda is +inf for the last entry).
struct TopoMemory {
  uint32_t dims = 0;
  std::vector<std::vector<float>> means;
  std::vector<uint32_t> frames;
  std::vector<int32_t> pi;
  std::vector<double> lambda;
};

// One level of the spatial SLINK hierarchy over the places: cluster[p] for each place p, the
// level's size and height (slink_hierarchy.h).
struct TopoLevel {
  double height_m = 0.0;
  uint32_t size = 0;
  std::vector<int32_t> cluster;
};

struct TopoMap {
  std::string frame = "map";  // what the map frame is (text, for people)
  // The map frame in the simulated world, for meters only (never used to localize); absent on
  // the robot.
  bool has_world_origin = false;
  Pose2d world_origin;
  std::vector<TopoNode> nodes;
  std::vector<TopoEdge> edges;
  std::vector<TopoPlace> places;
  TopoMemory memory;
  std::vector<TopoLevel> levels;
};

}  // namespace toponav::algorithms
