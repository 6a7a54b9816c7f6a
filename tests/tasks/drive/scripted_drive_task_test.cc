// The scripted drive alone: zero without odometry, the square's straight and turn phases, and
// waypoints visited in order.
#include "tasks/drive/scripted_drive_task.h"

#include <gtest/gtest.h>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

TEST(ScriptedDriveTask, ZeroWithoutOdometry) {
  ScriptedDriveTask task({});
  TaskHarness h(&task, "drive");
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  const VelocityMsg& cmd = h.Output<VelocityMsg>(kChannelCmdVel).value();
  EXPECT_EQ(cmd.v_mps, 0.0);
  EXPECT_EQ(cmd.omega_radps, 0.0);
}

TEST(ScriptedDriveTask, SquareGoesStraightThenTurns) {
  ScriptedDriveParams p;
  p.straight_s = 1.0;
  ScriptedDriveTask task(p);
  TaskHarness h(&task, "drive");
  auto odom = h.Input<OdometryMsg>(kChannelOdom);
  odom.Publish({}, TaskHarness::At(0));
  (void)h.Step(0);
  EXPECT_DOUBLE_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().v_mps, p.speed_mps);
  EXPECT_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().omega_radps, 0.0);
  (void)h.Step(50);  // 1 s: the corner
  EXPECT_DOUBLE_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().omega_radps, p.yaw_rate_radps);
  odom.Publish({0.0, 0.0, M_PI / 2.0, 0.0, 0.0}, TaskHarness::At(60));
  (void)h.Step(60);  // turned a quarter: straight again
  EXPECT_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().omega_radps, 0.0);
}

TEST(ScriptedDriveTask, WaypointsAreVisitedInOrder) {
  ScriptedDriveParams p;
  p.waypoints = {{1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}};
  ScriptedDriveTask task(p);
  TaskHarness h(&task, "drive");
  auto odom = h.Input<OdometryMsg>(kChannelOdom);
  odom.Publish({}, TaskHarness::At(0));
  (void)h.Step(0);
  EXPECT_GT(h.Output<VelocityMsg>(kChannelCmdVel).value().v_mps, 0.0);  // straight at it
  odom.Publish({0.95, 0.0, 0.0, 0.0, 0.0}, TaskHarness::At(5));
  (void)h.Step(5);  // the first is reached; the second is 90 degrees left: turn in place
  EXPECT_EQ(task.waypoints_reached(), 1U);
  EXPECT_EQ(h.Output<VelocityMsg>(kChannelCmdVel).value().v_mps, 0.0);
  EXPECT_GT(h.Output<VelocityMsg>(kChannelCmdVel).value().omega_radps, 0.0);
}

}  // namespace
}  // namespace toponav::tasks
