// drive with no mission: zero always, unless teleoperation was asked for; then the operator's
// velocity while it is fresh, and zero again once it is older than the timeout (a dead-man).
#include "tasks/drive/hold_task.h"

#include <gtest/gtest.h>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

OperatorMsg Velocity(double v, double w, int64_t frame) {
  OperatorMsg m;
  m.velocities = 1;
  m.cmd_v_mps = v;
  m.cmd_omega_radps = w;
  m.velocity_at_ns = TaskHarness::At(frame).count();
  return m;
}

TEST(HoldTask, WithoutTeleoperationEveryCommandIsZero) {
  HoldTask task;
  TaskHarness h(&task, "drive");
  ASSERT_TRUE(h.wire_status.ok());
  h.Step(0);
  const VelocityMsg c = h.Output<VelocityMsg>(kChannelCmdVel).value();
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_EQ(c.omega_radps, 0.0);
}

TEST(HoldTask, TeleoperationPassesAFreshVelocityAndStopsOnAnOldOne) {
  HoldTask task;
  task.TakeOperatorVelocity(0.5);
  TaskHarness h(&task, "drive");
  ASSERT_TRUE(h.wire_status.ok());
  auto op = h.Input<OperatorMsg>(kChannelOperator);
  op.Publish(OperatorMsg{}, TaskHarness::At(0));  // none yet
  h.Step(0);
  EXPECT_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().v_mps, 0.0);
  op.Publish(Velocity(0.3, -0.2, 5), TaskHarness::At(5));
  h.Step(10);  // 0.1 s old
  EXPECT_DOUBLE_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().v_mps, 0.3);
  EXPECT_DOUBLE_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().omega_radps, -0.2);
  h.Step(35);  // 0.6 s old: the dead-man stops it
  EXPECT_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().v_mps, 0.0);
  EXPECT_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().omega_radps, 0.0);
}

}  // namespace
}  // namespace toponav::tasks
