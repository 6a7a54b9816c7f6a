// laser: polls the front and rear URG-04LX every frame and, whenever the front laser delivers a
// scan (10 Hz), publishes the merged 360 degree scan (algorithms/perception/scan_merge.h) with
// the motion during each scan compensated from odometry.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    hal::Laser x2, odom (OdometryMsg, for v and omega)
//   outputs   scan (ScanMsg), stamped with the frame time of the merge
//   missing   a laser without a scan for stale_after_s is left out (its *_fresh flag false); no
//             scan at all: nothing is published, and the safety task stops after its timeout
#pragma once

#include "algorithms/geometry/pose2d.h"
#include "exec/task.h"
#include "hal/laser.h"
#include "tasks/messages.h"

namespace toponav::tasks {

// The lasers' mounting poses come with their scans (hal::LaserScan::mount_*).
struct LaserTaskParams {
  double stale_after_s = 0.3;
};

class LaserTask final : public exec::Task {
 public:
  LaserTask(hal::Laser* front, hal::Laser* rear, const LaserTaskParams& params)
      : front_(front), rear_(rear), params_(params) {}
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  struct Latest {
    hal::LaserScan scan;
    exec::Duration received{0};
    uint64_t count = 0;
  };
  void Append(const Latest& l, exec::Duration now);

  hal::Laser* front_;
  hal::Laser* rear_;
  LaserTaskParams params_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Writer<ScanMsg> scan_out_;
  Latest front_latest_;
  Latest rear_latest_;
  hal::LaserScan incoming_;
  ScanMsg msg_;
};

}  // namespace toponav::tasks
