// laser_loc: laser pose correction against the reference map (thesis section 4.3).
// Works in frames where a new merged scan arrived, at most every `laser_every` scans. Picks the
// reference node nearest the map pose (its reference structures built once while it stays the
// nearest), matches the scan to it (disks, then the allocation-free
// refinement, heading searched within +-0.6 rad of the prior) and publishes the pose with the
// match's covariance (rotated to the map frame, floored at 1 cm / 0.005 rad). The refinement
// may thin the scan (refine_spacing_m): a URG-04LX's returns near a wall are a centimetre apart.
// Corridors (scan_matcher.h, degenerate_info): along a direction the scan does not constrain the
// match would slide while claiming millimetres, so there the EKF's prior is kept and the fix's
// covariance says it does not know. The prior is worth keeping only once it has been anchored: a
// match constraining every direction has been published since the filter last started afresh
// (MapPoseMsg::restarts). Until then, after a global start a few decimetres off for instance,
// every direction is matched, so that weak features still pull the estimate.
//   inputs   scan (ScanMsg), map_pose (MapPoseMsg)
//   outputs  laser_fix (PoseFixMsg)
//   missing  no node within 1 m, too few points or a poor match: nothing is published
//            (kDegraded).
//
// Keyframes (beyond the thesis; a building the robot has not mapped, no map given): the reference
// nodes are the robot's own scans. The first scan becomes node 0 at the EKF's start pose (the map
// frame is the odom frame at the start); after a fix at least `spacing_m` from the node it
// matched, the scan becomes a new node at the fix's pose; with no node within reach (1 m, or
// 1.25 spacing_m when that is more; the matches failed for a while) a new node starts at the
// EKF's pose. Each later scan is matched against
// the nearest node, so the odometry's drift is corrected against what the robot saw there
// (heading from the gyro's bias above all), and a place revisited is matched against the nodes
// it left there. What remains is the matches' own error, accumulated from node to node in a
// building seen for the first time (no loop closure). At most `capacity` nodes, every node's
// scan reserved at construction; when full, no new node (counted).
// Rate and budget: the task table (exec/app/stack/task_table.cc). Everything is sized at
// construction; Step allocates nothing and throws nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/localization/reference_map.h"
#include "algorithms/localization/scan_matcher.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

struct LaserKeyframeParams {
  bool enabled = false;
  double spacing_m = 0.8;
  int capacity = 1000;
};

class LaserLocTask final : public exec::Task {
 public:
  // degenerate_info: ScanMatchParams's, once anchored (0: never); refine_spacing_m:
  // ScanMatchParams's (0: every point).
  LaserLocTask(const algorithms::ReferenceMap* map, int laser_every = 2,
               double degenerate_info = 0.0, double refine_spacing_m = 0.0,
               const LaserKeyframeParams& keyframes = {});
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  uint64_t fixes() const { return fixes_; }
  // Fixes whose match kept the prior along an unconstrained direction.
  uint64_t degenerate_fixes() const { return degenerate_fixes_; }
  bool anchored() const { return anchored_; }
  // Keyframe mode: the nodes made so far (the first `keyframes()` of keyframe_map()), those started
  // without a match (no node within 1 m), and the new nodes refused because the map was full.
  bool keyframe_mode() const { return kf_.enabled; }
  size_t keyframes() const { return keyframes_; }
  std::span<const algorithms::ReferenceNode> keyframe_map() const {
    return {own_.data(), keyframes_};
  }
  uint64_t keyframes_unmatched() const { return keyframes_unmatched_; }
  uint64_t keyframes_refused() const { return keyframes_refused_; }

 private:
  // The nodes matched against: the given map's, or the first keyframes_ of own_.
  std::span<const algorithms::ReferenceNode> Nodes() const;
  // A new keyframe from the scan in xs_/ys_ (its first n points) at `pose`; false when full.
  bool AddKeyframe(const algorithms::Pose2d& pose, size_t n);

  const algorithms::ReferenceMap* map_;
  LaserKeyframeParams kf_;
  algorithms::ReferenceMap own_;  // keyframe mode: capacity nodes, each scan reserved
  size_t keyframes_ = 0;
  uint64_t keyframes_unmatched_ = 0, keyframes_refused_ = 0;
  int every_;
  algorithms::ScanMatcher matcher_;
  std::vector<double> xs_, ys_;
  exec::Reader<ScanMsg> scan_in_;
  exec::Reader<MapPoseMsg> pose_in_;
  exec::Writer<PoseFixMsg> fix_out_;
  uint64_t last_scan_seq_ = 0;
  uint64_t scans_ = 0;
  uint64_t fixes_ = 0;
  uint64_t degenerate_fixes_ = 0;
  double degenerate_info_;
  bool anchored_ = false;
  uint64_t restarts_seen_ = 0;
  // The node the matcher holds as its reference (its disks, hashes and normals built): kept
  // while the robot stays nearest to it, so most fixes only cover the current scan.
  int reference_node_ = -1;
};

}  // namespace toponav::tasks
