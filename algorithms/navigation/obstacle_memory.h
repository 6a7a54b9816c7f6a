// The obstacle set O = O_v U O_r of eq. 2.9: the disks of the current scan plus recently seen
// disks (eq. 2.13) that the current scan cannot confirm or refute.
//
// Disks are kept in the odom frame, which is the thesis's "transform to the robot's current frame
// by relative odometry" done once at insertion instead of at every use. On each scan:
//   - remembered disks older than horizon_s (K dt = 300 x 0.03 s = 9 s, table 2.2) are dropped;
//   - a remembered disk inside the scan's visible region (the reading towards its centre reaches
//     its near edge, less 5 cm of noise) is dropped: the current disks describe that place now,
//     whether the obstacle is still there or has gone (eq. 2.13's visibility condition, errata
//     reading); so is one whose centre lies in a current disk;
//   - the rest (occluded, or in a direction with no reading) are kept, and the new scan's disks
//     are added.
// Storage is a fixed array sized at construction: no allocation per scan. When full, the oldest
// disks go first.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/navigation/covering_disks.h"

namespace toponav::algorithms {

class ObstacleMemory {
 public:
  explicit ObstacleMemory(size_t capacity = 4096, double horizon_s = 9.0);

  // `scan_disks` are in base_link at `robot` (odom frame); `polar` is the same scan.
  void Update(const Pose2d& robot, std::span<const Disk> scan_disks, const PolarScan& polar,
              int64_t now_ns);
  void Clear() { count_ = 0; }

  std::span<const Disk> disks() const { return {disks_.data(), count_}; }  // odom frame
  size_t size() const { return count_; }

 private:
  std::vector<Disk> disks_;
  std::vector<Disk> scratch_;
  size_t count_ = 0;
  int64_t horizon_ns_;
};

}  // namespace toponav::algorithms
