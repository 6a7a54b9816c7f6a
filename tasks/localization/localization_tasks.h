// The localization tasks (thesis chapter 4) over a reference map:
//
// laser_loc  every frame; works when a new merged scan arrived this frame, at most every
//            `laser_every` scans (5 Hz with the 10 Hz lasers). Picks the reference node nearest
//            the map pose, matches the scan to it (disks, then the allocation-free refinement,
//            heading searched within +-0.6 rad of the prior) and publishes the pose with the
//            match's covariance (rotated to the map frame, floored at 1 cm / 0.005 rad).
//            inputs scan, map_pose; outputs laser_fix. No node within 1 m, too few points or a
//            poor match: nothing is published (kDegraded).
// camera_loc every frame; works when a new panorama arrived this frame, at most every
//            `camera_every` frames. Position by local interpolation (eqs. 4.1-4.6), heading
//            from the DFC phase against the most similar node (eqs. 4.8-4.12); publishes them
//            with a fixed covariance. inputs panorama; outputs camera_fix.
// ekf        50 Hz. Predicts with the odometry increment since the last frame and fuses each new
//            fix (algorithms/localization/pose_ekf.h). inputs odom, laser_fix, camera_fix;
//            outputs map_pose (degraded after 5 s without a fused fix).
// Everything is sized at construction; Step allocates nothing and throws nothing.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/localization/appearance.h"
#include "algorithms/localization/pose_ekf.h"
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
};

class CameraLocTask final : public exec::Task {
 public:
  CameraLocTask(const algorithms::ReferenceMap* map, int camera_every = 25);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;
  uint64_t fixes() const { return fixes_; }

 private:
  const algorithms::ReferenceMap* map_;
  int every_;
  algorithms::DfcComputer dfc_;
  std::vector<algorithms::AppearanceNode> nodes_;
  algorithms::Dfc current_;
  exec::Reader<PanoramaMsg> pano_in_;
  exec::Writer<PoseFixMsg> fix_out_;
  uint64_t last_seq_ = 0;
  int64_t last_frame_ = -1000000;
  uint64_t fixes_ = 0;
};

class EkfTask final : public exec::Task {
 public:
  EkfTask(const algorithms::Pose2d& start, double frame_s);
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  algorithms::PoseEkf ekf_;
  double frame_s_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Reader<PoseFixMsg> laser_in_;
  exec::Reader<PoseFixMsg> camera_in_;
  exec::Writer<MapPoseMsg> pose_out_;
  OdometryMsg last_odom_;
  bool have_odom_ = false;
  uint64_t laser_seq_ = 0, camera_seq_ = 0;
  exec::Duration last_fused_{0};
};

}  // namespace toponav::tasks
