// laser_loc alone: a fix from the scan matched against the nearest reference node, only in
// frames with a new scan, every `laser_every` scans, and none without a node nearby.
#include "tasks/localization/laser_loc_task.h"

#include <gtest/gtest.h>

#include "tests/support/room_scan.h"
#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using algorithms::Pose2d;
using testing::TaskHarness;

algorithms::ReferenceMap OneNode(const Pose2d& pose) {
  algorithms::ReferenceMap map(1);
  map[0].pose = pose;
  testing::RoomScan(pose, &map[0].xs, &map[0].ys);
  return map;
}

ScanMsg ScanFrom(const Pose2d& pose) {
  std::vector<double> xs, ys;
  testing::RoomScan(pose, &xs, &ys);
  ScanMsg m;
  m.count = static_cast<uint32_t>(std::min(xs.size(), ScanMsg::kMaxPoints));
  for (size_t i = 0; i < m.count; ++i) {
    m.x_m[i] = static_cast<float>(xs[i]);
    m.y_m[i] = static_cast<float>(ys[i]);
  }
  return m;
}

struct LaserLocRig {
  explicit LaserLocRig(const algorithms::ReferenceMap* map, int every) : task(map, every) {}
  LaserLocTask task;
  TaskHarness h{&task, "laser_loc"};
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Writer<MapPoseMsg> pose = h.Input<MapPoseMsg>(kChannelMapPose);
  void Prior(const Pose2d& p, int64_t frame) {
    MapPoseMsg m;
    m.x_m = p.x_m;
    m.y_m = p.y_m;
    m.yaw_rad = p.yaw_rad;
    pose.Publish(m, TaskHarness::At(frame));
  }
};

TEST(LaserLocTask, FixRecoversThePoseFromAPerturbedPrior) {
  const algorithms::ReferenceMap map = OneNode({1.0, 1.0, 0.0});
  LaserLocRig r(&map, 1);
  const Pose2d truth{1.15, 0.9, 0.05};
  r.Prior({1.05, 1.0, 0.0}, 0);
  r.scan.Publish(ScanFrom(truth), TaskHarness::At(0));
  EXPECT_EQ(r.h.Step(0), exec::StepStatus::kOk);
  const auto fix = r.h.Output<PoseFixMsg>(kChannelLaserFix);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix.value().x_m, truth.x_m, 0.01);
  EXPECT_NEAR(fix.value().y_m, truth.y_m, 0.01);
  EXPECT_NEAR(fix.value().yaw_rad, truth.yaw_rad, 0.005);
  EXPECT_GE(fix.value().covariance[0], 1e-4);  // floored at 1 cm
  EXPECT_EQ(fix.value().node, 0U);
}

TEST(LaserLocTask, WorksOnlyOnNewScansAndEveryNth) {
  const algorithms::ReferenceMap map = OneNode({1.0, 1.0, 0.0});
  LaserLocRig r(&map, 2);
  r.Prior({1.0, 1.0, 0.0}, 0);
  r.scan.Publish(ScanFrom({1.0, 1.0, 0.0}), TaskHarness::At(0));
  (void)r.h.Step(0);
  (void)r.h.Step(1);  // the same scan, a frame later: nothing
  EXPECT_EQ(r.task.fixes(), 1U);
  r.scan.Publish(ScanFrom({1.0, 1.0, 0.0}), TaskHarness::At(5));
  (void)r.h.Step(5);  // the second scan is skipped (every 2nd)
  EXPECT_EQ(r.task.fixes(), 1U);
  r.scan.Publish(ScanFrom({1.0, 1.0, 0.0}), TaskHarness::At(10));
  (void)r.h.Step(10);
  EXPECT_EQ(r.task.fixes(), 2U);
}

TEST(LaserLocTask, NoNodeNearbyIsDegradedWithoutAFix) {
  const algorithms::ReferenceMap map = OneNode({1.0, 1.0, 0.0});
  LaserLocRig r(&map, 1);
  r.Prior({4.0, -1.5, 0.0}, 0);  // 3.5 m from the node
  r.scan.Publish(ScanFrom({4.0, -1.5, 0.0}), TaskHarness::At(0));
  EXPECT_EQ(r.h.Step(0), exec::StepStatus::kDegraded);
  EXPECT_FALSE(r.h.Output<PoseFixMsg>(kChannelLaserFix).has_value());
}

}  // namespace
}  // namespace toponav::tasks
