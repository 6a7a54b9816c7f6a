// laser_loc: laser pose correction against the reference map (thesis section 4.3).
// Works in frames where a new merged scan arrived, at most every `laser_every` scans. Picks the
// reference node nearest the map pose (its reference structures built once while it stays the
// nearest), matches the scan to it (disks, then the allocation-free
// refinement, heading searched within +-0.6 rad of the prior) and publishes the pose with the
// match's covariance (rotated to the map frame, floored at 1 cm / 0.005 rad).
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
  LaserLocTask(const algorithms::ReferenceMap* map, int laser_every = 2);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  uint64_t fixes() const { return fixes_; }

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
  // The node the matcher holds as its reference (its disks, hashes and normals built): kept
  // while the robot stays nearest to it, so most fixes only cover the current scan.
  int reference_node_ = -1;
};

}  // namespace toponav::tasks
