// base_rx alone: feedback frames in, base_state and odom out, nothing without a frame.
#include "tasks/base/base_rx_task.h"

#include <gtest/gtest.h>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

algorithms::WheelOdometryParams Odometry() {
  algorithms::WheelOdometryParams p;
  p.wheel_base_m = 0.23;
  p.m_per_tick = 0.001;
  return p;
}

TEST(BaseRxTask, NoFrameNoPublication) {
  testing::FakeBase base;
  BaseRxTask task(&base, Odometry());
  testing::TaskHarness h(&task, "base_rx");
  ASSERT_TRUE(h.wire_status.ok());
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  EXPECT_FALSE(h.Output<OdometryMsg>(kChannelOdom).has_value());
  EXPECT_FALSE(h.Output<BaseStateMsg>(kChannelBaseState).has_value());
}

TEST(BaseRxTask, EncoderTicksBecomeOdometryAndHazardsPassThrough) {
  testing::FakeBase base;
  base.health_value.connected = true;
  base.health_value.frames_ok = 7;
  hal::BaseFeedback f;
  f.device_time_ms = 1000;
  base.feedback.push_back(f);
  f.device_time_ms = 1020;
  f.left_encoder = 100;  // both wheels 0.1 m forward
  f.right_encoder = 100;
  f.bumper = 2;
  f.battery_v = 15.1;
  base.feedback.push_back(f);
  BaseRxTask task(&base, Odometry());
  testing::TaskHarness h(&task, "base_rx");
  EXPECT_EQ(h.Step(0), exec::StepStatus::kOk);
  EXPECT_EQ(h.Step(1), exec::StepStatus::kOk);
  const auto odom = h.Output<OdometryMsg>(kChannelOdom);
  ASSERT_TRUE(odom.has_value());
  EXPECT_NEAR(odom.value().x_m, 0.1, 1e-9);
  EXPECT_NEAR(odom.value().y_m, 0.0, 1e-9);
  EXPECT_NEAR(odom.value().v_mps, 0.1 / 0.02, 1e-6);  // over the base's own 20 ms
  EXPECT_EQ(odom.stamp(), testing::TaskHarness::At(1));
  const auto state = h.Output<BaseStateMsg>(kChannelBaseState);
  EXPECT_TRUE(state.value().hazard());
  EXPECT_EQ(state.value().frames_ok, 7U);
  EXPECT_TRUE(state.value().connected);
  EXPECT_DOUBLE_EQ(state.value().battery_v, 15.1);
}

}  // namespace
}  // namespace toponav::tasks
