// laser alone: merges the two lasers in base_link on each front scan, leaves a stale laser out,
// and publishes on the rear laser's scans when the front one is gone.
#include "tasks/laser/laser_task.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

// Three readings at -0.1, 0, 0.1 rad, all at `range_m`, from a laser mounted at (x, 0, yaw).
hal::LaserScan Scan(double mount_x_m, double mount_yaw_rad, float range_m) {
  hal::LaserScan s;
  s.angle_min_rad = -0.1;
  s.angle_increment_rad = 0.1;
  s.range_min_m = 0.02;
  s.range_max_m = 5.6;
  s.mount_x_m = mount_x_m;
  s.mount_yaw_rad = mount_yaw_rad;
  s.count = 3;
  s.ranges_m = {};
  for (int i = 0; i < 3; ++i) s.ranges_m[static_cast<size_t>(i)] = range_m;
  return s;
}

TEST(LaserTask, MergesBothLasersInBaseLink) {
  testing::FakeLaser front, rear;
  front.items.push_back(Scan(0.1, 0.0, 1.0f));
  rear.items.push_back(Scan(-0.1, M_PI, 2.0f));
  LaserTask task(&front, &rear, {});
  TaskHarness h(&task, "laser");
  EXPECT_EQ(h.Step(0), exec::StepStatus::kOk);
  const auto out = h.Output<ScanMsg>(kChannelScan);
  ASSERT_TRUE(out.has_value());
  const ScanMsg& m = out.value();
  EXPECT_EQ(m.count, 6U);
  EXPECT_EQ(m.front_count, 3U);
  EXPECT_TRUE(m.front_fresh && m.rear_fresh);
  EXPECT_NEAR(m.x_m[1], 1.1, 1e-5);   // front, straight ahead: mount 0.1 + 1.0
  EXPECT_NEAR(m.x_m[4], -2.1, 1e-5);  // rear, straight behind: mount -0.1 - 2.0
  EXPECT_NEAR(m.y_m[4], 0.0, 1e-5);
}

TEST(LaserTask, StaleRearIsLeftOutAndNothingWithoutScans) {
  testing::FakeLaser front, rear;
  LaserTask task(&front, &rear, {});
  TaskHarness h(&task, "laser");
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  EXPECT_FALSE(h.Output<ScanMsg>(kChannelScan).has_value());
  rear.items.push_back(Scan(-0.1, M_PI, 2.0f));
  front.items.push_back(Scan(0.1, 0.0, 1.0f));
  (void)h.Step(1);
  front.items.push_back(Scan(0.1, 0.0, 1.0f));
  EXPECT_EQ(h.Step(30), exec::StepStatus::kDegraded);  // rear scan 0.58 s old
  const ScanMsg& m = h.Output<ScanMsg>(kChannelScan).value();
  EXPECT_FALSE(m.rear_fresh);
  EXPECT_EQ(m.count, 3U);
}

TEST(LaserTask, RearLeadsWhenTheFrontIsGone) {
  testing::FakeLaser front, rear;
  LaserTask task(&front, &rear, {});
  TaskHarness h(&task, "laser");
  rear.items.push_back(Scan(-0.1, M_PI, 2.0f));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kDegraded);
  const auto out = h.Output<ScanMsg>(kChannelScan);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out.value().front_count, 0U);
  EXPECT_EQ(out.value().count, 3U);
}

}  // namespace
}  // namespace toponav::tasks
