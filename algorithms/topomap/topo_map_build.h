// Places and the hierarchy over an explored node sequence (thesis appendix D, sections 5.4-5.5):
// the nodes, in the order exploration recorded them, are the appearance stream.
//
//   1. Each frame's features (place_features.h): the camera descriptor when there is one, and
//      the depth profile of the scan (its laser bubble, eq. 3.1, in kBubbleBins bins). The
//      frames are an appearance stream recorded as the robot explored (every few decimetres), or
//      the nodes themselves.
//   2. Place detection (place_detector.h) over that stream; each detected place is recognized in
//      the place memory (eqs. D.1-D.2) and updated, or learned (incremental SLINK).
//   3. A place of the map is a place-memory entry: a node belongs to the place of its frame.
//      Nodes no detected place took (below plenitude) join the place of the node they were
//      reached from (their edge's other end), so every node has a place.
//   4. The spatial SLINK levels (slink_hierarchy.h) over the places: two places are joined when
//      an edge links their nodes, at the distance between their centroids (eq. 5.4).
// Runs after a mission (or between its frames, in the session), not in a fixed-rate task.
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/localization/appearance.h"
#include "algorithms/places/place_detector.h"
#include "algorithms/places/place_features.h"
#include "algorithms/places/place_learner.h"
#include "algorithms/places/place_memory.h"
#include "algorithms/topomap/slink_hierarchy.h"
#include "algorithms/topomap/topo_map.h"

namespace toponav::algorithms {

inline constexpr int kBubbleBins = 72;  // 5 degree bins for the depth profile

struct TopoBuildParams : PlaceLearnerParams {
  LevelCriterion criterion = LevelCriterion::kThird;
};

// The laser bubble's depth per bin (laser_bubble.h, eq. 3.1: open bins at tau_max), as the
// place features take it; `bubble` has depths_m.size() bins.
void BubbleDepths(const LaserBubble& bubble, std::span<float> depths_m);

// The place graph's edges: two places joined when an edge links their nodes, at the distance
// between their centroids (eq. 5.4), each pair once, in order.
std::vector<PlaceEdge> PlaceEdges(const TopoMap& map);

// The appearance stream places are detected on: one entry per frame, in the order the robot saw
// them (every few decimetres of travel, as the tuning's node sequences are; or the nodes).
struct PlaceStream {
  std::vector<AppearanceDescriptor> cameras;  // one per frame, or empty (no camera)
  std::vector<std::array<float, kBubbleBins>> depths;
  std::vector<Pose2d> poses;  // where each frame was seen from (the bubble's robot frame)
};

// The pose of a bubble's depth profile (BubbleDepths) seen from `pose`.
inline FramePose BubbleFramePose(const Pose2d& pose) { return {pose, M_PI / kBubbleBins}; }

// Fills map->places, map->memory, map->levels and every node's place from the stream's places
// (node i takes the place of frame node_frame[i]) and map->edges.
void BuildPlaces(const TopoBuildParams& params, const PlaceStream& stream,
                 std::span<const int32_t> node_frame, TopoMap* map);
// The last steps of both, for places learned elsewhere (as the robot explored): every node's
// place is its entry in `memory` (or -1); fills map->places, map->memory and map->levels.
void PlacesFromEntries(const PlaceMemory& memory, LevelCriterion criterion, TopoMap* map);
// The same with the nodes themselves as the stream (their scans' depths; `cameras` empty or one
// descriptor per node).
void BuildPlaces(const TopoBuildParams& params, std::span<const AppearanceDescriptor> cameras,
                 TopoMap* map);

}  // namespace toponav::algorithms
