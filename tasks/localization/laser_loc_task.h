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
// Rate and budget: the task table (exec/app/stack/task_table.cc). Everything is sized at
// construction; Step allocates nothing and throws nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/localization/reference_map.h"
#include "algorithms/localization/scan_matcher.h"
#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class LaserLocTask final : public exec::Task {
 public:
  // degenerate_info: ScanMatchParams's, once anchored (0: never); refine_spacing_m:
  // ScanMatchParams's (0: every point).
  LaserLocTask(const algorithms::ReferenceMap* map, int laser_every = 2,
               double degenerate_info = 0.0, double refine_spacing_m = 0.0);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  uint64_t fixes() const { return fixes_; }
  // Fixes whose match kept the prior along an unconstrained direction.
  uint64_t degenerate_fixes() const { return degenerate_fixes_; }
  bool anchored() const { return anchored_; }

 private:
  const algorithms::ReferenceMap* map_;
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
