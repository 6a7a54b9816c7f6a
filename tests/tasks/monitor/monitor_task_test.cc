// monitor alone: battery percent as kobuki_core, distance from odometry, nothing without a base.
#include "tasks/monitor/monitor_task.h"

#include <gtest/gtest.h>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

TEST(MonitorTask, BatteryPercentFollowsKobukiCore) {
  EXPECT_DOUBLE_EQ(BatteryPercent(16.5), 100.0);
  EXPECT_DOUBLE_EQ(BatteryPercent(13.2), 5.0);
  EXPECT_DOUBLE_EQ(BatteryPercent(10.0), 0.0);
}

TEST(MonitorTask, NothingWithoutBaseState) {
  MonitorTask task;
  testing::TaskHarness h(&task, "monitor");
  auto odom = h.Input<OdometryMsg>(kChannelOdom);
  odom.Publish({}, exec::Duration(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  EXPECT_FALSE(h.Output<HealthMsg>(kChannelHealth).has_value());
}

TEST(MonitorTask, DistanceAccumulatesAndLowBatteryIsFlagged) {
  MonitorTask task;
  testing::TaskHarness h(&task, "monitor");
  auto base = h.Input<BaseStateMsg>(kChannelBaseState);
  auto odom = h.Input<OdometryMsg>(kChannelOdom);
  BaseStateMsg b;
  b.battery_v = 13.9;
  b.frames_ok = 12;
  base.Publish(b, exec::Duration(0));
  odom.Publish({0.0, 0.0, 0.0, 0.0, 0.0}, exec::Duration(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kOk);
  odom.Publish({3.0, 4.0, 0.0, 0.0, 0.0}, testing::TaskHarness::At(50));
  EXPECT_EQ(h.Step(50), exec::StepStatus::kOk);
  const HealthMsg& out = h.Output<HealthMsg>(kChannelHealth).value();
  EXPECT_DOUBLE_EQ(out.distance_m, 5.0);
  EXPECT_TRUE(out.low_battery);
  EXPECT_EQ(out.base_frames_ok, 12U);
}

}  // namespace
}  // namespace toponav::tasks
