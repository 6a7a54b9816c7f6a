// The places the robot learns as it explores, and the hierarchy over them, built online (issue
// 14, item 4; thesis appendix D and sections 5.4-5.5). The exploration task's second worker job
// (exec/worker.h): at one release the task hands over the appearance frames recorded since the
// last hand-off and a copy of its map's nodes and edges (Prepare: no allocation); off the
// real-time thread the job runs place detection, recognition and learning over the new frames
// (place_learner.h), gives the nodes whose place is now known that place, and adds them to the
// hierarchical map (online_hierarchy.h: a new place in place, a revisit by a rebuild); the task
// takes the result a fixed number of releases later, so replay sees the same map.
//
// Which place a node joins: the place whose frames hold the frame recorded at the node. A node
// whose frame fell between places (too few frames for plenitude, a doorway) joins the place that
// follows, the one the robot was walking into; after the last place, or with no frame, its
// parent's (the node it was reached from). A node's place is known once a place has closed at or
// after its frame, so nodes join in the order they were recorded.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/exploration/explored_map.h"
#include "algorithms/localization/appearance.h"
#include "algorithms/places/place_learner.h"
#include "algorithms/topomap/online_hierarchy.h"
#include "algorithms/topomap/topo_map_build.h"

namespace toponav::tasks {

class PlaceJob {
 public:
  // The frames are the task's own arrays (the job reads entries below the count handed over,
  // which the task no longer writes).
  PlaceJob(const algorithms::PlaceLearnerParams& params, size_t max_nodes,
           std::span<const algorithms::AppearanceDescriptor> frame_descriptors,
           std::span<const std::array<float, algorithms::kBubbleBins>> frame_depths,
           std::span<const algorithms::Pose2d> frame_poses);

  // In the task's release: what the next Run reads. `frames`: the stream's length now;
  // `node_frame[i]`: the frame recorded at node i (-1: none); `last`: the end of the run (the
  // open place is flushed and every node is placed).
  void Prepare(size_t frames, const algorithms::ExploredMap& map,
               std::span<const int32_t> node_frame, bool last);
  // On the worker.
  void Run();

  // Results (read after the task took the job).
  const algorithms::OnlineHierarchy& hierarchy() const { return hierarchy_; }
  const algorithms::PlaceLearner& learner() const { return learner_; }
  // Node i's place-memory entry, for the nodes placed so far (hierarchy().nodes() of them).
  const std::vector<int32_t>& node_entry() const { return node_entry_; }
  size_t frames_done() const { return frames_done_; }
  // Every place detected so far, in stream order, with the memory place that took it.
  const std::vector<algorithms::LearnedPlace>& taken() const { return taken_; }
  int64_t detected() const { return detected_; }
  int64_t recognized() const { return recognized_; }
  bool finished() const { return finished_; }
  // Per place added (or rebuild), the thread CPU time of the hierarchy's update in us: a
  // measurement for the summary, never logged (it differs from run to run).
  const std::vector<double>& in_place_us() const { return in_place_us_; }
  const std::vector<double>& rebuild_us() const { return rebuild_us_; }
  // Per frame, the thread CPU time of its features, detection and (when a place ends with it)
  // recognition or learning, in us (the same kind of measurement).
  const std::vector<double>& detect_us() const { return detect_us_; }
  // A digest of the places and their SLINK levels, for the exploration status (and the log).
  uint64_t Digest() const;

 private:
  void Take(const algorithms::LearnedPlace& place);
  // The entry for node i (its frame f, or -1), or -2 when not known yet.
  int32_t EntryOf(size_t node, int32_t frame) const;
  void PlaceNewNodes();

  algorithms::PlaceLearner learner_;
  std::span<const algorithms::AppearanceDescriptor> frame_desc_;
  std::span<const std::array<float, algorithms::kBubbleBins>> frame_depths_;
  std::span<const algorithms::Pose2d> frame_poses_;
  // The task's copy (Prepare).
  size_t frames_in_ = 0;
  bool last_ = false;
  std::vector<algorithms::Pose2d> node_pose_;
  std::vector<int32_t> node_parent_, node_frame_;
  size_t nodes_in_ = 0;
  struct Edge {
    int32_t from, to;
    double cost_m;
  };
  std::vector<Edge> edges_;
  size_t edges_in_ = 0;
  // The job's own state.
  size_t frames_done_ = 0;
  std::vector<int32_t> frame_entry_;             // per frame: the entry of its place, -1
  std::vector<algorithms::LearnedPlace> taken_;  // in order
  int64_t closed_frame_ = -1;                    // the last frame of the last place taken
  std::vector<int32_t> node_entry_;              // per placed node
  std::vector<int32_t> place_of_entry_;          // entry -> the hierarchy's place, -1
  size_t edges_done_ = 0;
  int64_t detected_ = 0, recognized_ = 0;
  bool finished_ = false;
  algorithms::OnlineHierarchy hierarchy_;
  std::vector<double> in_place_us_, rebuild_us_, detect_us_;
};

}  // namespace toponav::tasks
