// The operator's commands as bytes (operator_wire.h) and the operator task: frames survive being
// split and garbage, corrupt frames and absurd numbers are refused and counted, and each accepted
// goal or pose is a new count on the channel.
#include "tasks/operator/operator_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

OperatorCommand Goal(double x, double y, double yaw) {
  OperatorCommand c;
  c.kind = OperatorKind::kGoal;
  c.x_m = x;
  c.y_m = y;
  c.yaw_rad = yaw;
  return c;
}

TEST(OperatorWire, RoundTripsThroughSplitPushes) {
  OperatorCommand pose;
  pose.kind = OperatorKind::kInitialPose;
  pose.seq = 7;
  pose.x_m = -1.25;
  pose.y_m = 3.5;
  pose.yaw_rad = 0.5;
  pose.var_x = 0.04;
  pose.var_y = 0.09;
  pose.var_yaw = 0.01;
  const auto f = EncodeOperatorCommand(pose);
  OperatorDecoder d;
  OperatorCommand out;
  d.Push(std::span<const uint8_t>(f.data(), 10));
  EXPECT_FALSE(d.Next(&out));  // a partial frame waits for the rest
  d.Push(std::span<const uint8_t>(f.data() + 10, f.size() - 10));
  ASSERT_TRUE(d.Next(&out));
  EXPECT_EQ(out.kind, OperatorKind::kInitialPose);
  EXPECT_EQ(out.seq, 7U);
  EXPECT_DOUBLE_EQ(out.x_m, -1.25);
  EXPECT_DOUBLE_EQ(out.y_m, 3.5);
  EXPECT_DOUBLE_EQ(out.var_y, 0.09);
  EXPECT_DOUBLE_EQ(out.var_yaw, 0.01);
  EXPECT_FALSE(d.Next(&out));
}

TEST(OperatorWire, CrcIsTheIeeeOne) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(Crc32(check), 0xCBF43926u);  // the standard check value of CRC-32/ISO-HDLC
}

TEST(OperatorWire, GarbageAndCorruptFramesAreSkippedAndCounted) {
  auto good = EncodeOperatorCommand(Goal(1.0, 2.0, 0.0));
  auto bad = EncodeOperatorCommand(Goal(5.0, 5.0, 0.0));
  bad[20] ^= 0x01;  // one bit flipped: the CRC no longer matches
  std::vector<uint8_t> bytes = {0x00, 'T', 0x13, 0xFF};  // garbage, with a false magic start
  bytes.insert(bytes.end(), bad.begin(), bad.end());
  bytes.insert(bytes.end(), good.begin(), good.end());
  OperatorDecoder d;
  d.Push(bytes);
  OperatorCommand out;
  ASSERT_TRUE(d.Next(&out));
  EXPECT_DOUBLE_EQ(out.x_m, 1.0);  // the good frame, not the corrupt one
  EXPECT_FALSE(d.Next(&out));
  EXPECT_EQ(d.bad_frames(), 1U);
  EXPECT_GT(d.skipped_bytes(), 0U);
}

TEST(OperatorTask, PublishesEachGoalAndPoseAsANewCountAndRefusesAbsurdOnes) {
  exec::BytePipe rx(4096);
  exec::PipeStream port(&rx, nullptr);
  OperatorTask task(&port);
  TaskHarness h(&task, "operator");
  ASSERT_TRUE(h.wire_status.ok());
  EXPECT_EQ(h.Step(0), exec::StepStatus::kOk);
  const auto out = h.Output<OperatorMsg>(kChannelOperator);
  EXPECT_EQ(out.value().goals, 0U);

  rx.Push(EncodeOperatorCommand(Goal(2.0, -1.0, 3.0 * M_PI)));  // yaw wrapped to pi
  EXPECT_EQ(h.Step(5), exec::StepStatus::kOk);
  EXPECT_EQ(out.value().goals, 1U);
  EXPECT_DOUBLE_EQ(out.value().goal_x_m, 2.0);
  EXPECT_NEAR(std::fabs(out.value().goal_yaw_rad), M_PI, 1e-12);

  rx.Push(EncodeOperatorCommand(Goal(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0)));
  rx.Push(EncodeOperatorCommand(Goal(2e4, 0.0, 0.0)));  // beyond kMaxRange_m
  OperatorCommand pose;
  pose.kind = OperatorKind::kInitialPose;
  pose.var_x = -0.1;  // a negative variance
  rx.Push(EncodeOperatorCommand(pose));
  EXPECT_EQ(h.Step(10), exec::StepStatus::kDegraded);
  EXPECT_EQ(out.value().goals, 1U);  // the last good goal stays
  EXPECT_DOUBLE_EQ(out.value().goal_x_m, 2.0);
  EXPECT_EQ(out.value().poses, 0U);
  EXPECT_EQ(out.value().refused, 3U);

  OperatorCommand fast;
  fast.kind = OperatorKind::kVelocity;
  fast.x_m = 3.0;  // beyond kMaxSpeed_mps
  rx.Push(EncodeOperatorCommand(fast));
  fast.x_m = 0.2;
  fast.yaw_rad = 0.5;
  rx.Push(EncodeOperatorCommand(fast));
  EXPECT_EQ(h.Step(12), exec::StepStatus::kDegraded);
  EXPECT_EQ(out.value().refused, 4U);
  EXPECT_EQ(out.value().velocities, 1U);
  EXPECT_DOUBLE_EQ(out.value().cmd_v_mps, 0.2);
  EXPECT_DOUBLE_EQ(out.value().cmd_omega_radps, 0.5);
  EXPECT_EQ(out.value().velocity_at_ns, TaskHarness::At(12).count());

  pose.var_x = 0.25;
  pose.x_m = 1.5;
  rx.Push(EncodeOperatorCommand(pose));
  EXPECT_EQ(h.Step(15), exec::StepStatus::kOk);
  EXPECT_EQ(out.value().poses, 1U);
  EXPECT_DOUBLE_EQ(out.value().pose_x_m, 1.5);
  EXPECT_DOUBLE_EQ(out.value().pose_var_x, 0.25);
}

}  // namespace
}  // namespace toponav::tasks
