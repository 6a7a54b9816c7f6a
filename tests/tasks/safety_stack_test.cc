// The safety behaviour of the whole stack on the simulated base: stops in the same frame on a
// bumper, stops on stale base feedback.
#include <gtest/gtest.h>

#include "algorithms/safety/velocity_governor.h"
#include "tasks/messages.h"
#include "tests/support/sim_stack.h"

namespace toponav::tasks {
namespace {

using algorithms::StopReason;

TEST(SafetyStackTest, BumperStopsTheBaseInTheSameFrame) {
  testing::SimStack s(testing::ScriptedDrive());
  ASSERT_TRUE(s.build_status.ok()) << s.build_status.message();
  s.executive.Run(150);  // 3 s: the robot is driving
  auto safe = s.executive.bus().Peek<VelocityMsg>(kChannelSafeCmd);
  ASSERT_TRUE(safe.has_value());
  ASSERT_GT(safe.value().v_mps, 0.05);
  s.sim.set_scripted_bumper(2);  // centre bumper, seen in the next frame's feedback
  const int64_t frame = s.executive.next_frame();
  s.executive.RunFrame();
  EXPECT_EQ(safe.stamp(), exec::Milliseconds(frame * 20));
  EXPECT_EQ(safe.value().v_mps, 0.0);
  EXPECT_EQ(safe.value().omega_radps, 0.0);
  EXPECT_EQ(safe.value().stop_reason, static_cast<uint8_t>(StopReason::kHazard));
  s.executive.RunFrame();  // the base decodes the command bytes sent in that frame
  EXPECT_EQ(s.sim.base().commanded_v_mps(), 0.0);
  EXPECT_EQ(s.sim.base().commanded_omega_radps(), 0.0);
  EXPECT_LT(s.sim.base().v_mps(), 0.3);  // and brakes at its deceleration limit
}

TEST(SafetyStackTest, StaleBaseFeedbackStops) {
  testing::SimStack s(testing::ScriptedDrive());
  ASSERT_TRUE(s.build_status.ok());
  s.executive.Run(150);
  s.base_gate.open = false;  // unplugged
  auto safe = s.executive.bus().Peek<VelocityMsg>(kChannelSafeCmd);
  int frames_until_stop = 0;
  while (safe.value().stop_reason != static_cast<uint8_t>(StopReason::kStaleBase) &&
         frames_until_stop < 50) {
    s.executive.RunFrame();
    ++frames_until_stop;
  }
  EXPECT_EQ(safe.value().v_mps, 0.0);
  // base_timeout_s = 0.1 s = 5 frames; the sixth frame without feedback stops.
  EXPECT_EQ(frames_until_stop, 6);
  s.base_gate.open = true;  // replugged: the stack drives again
  s.executive.Run(100);
  EXPECT_EQ(safe.value().stop_reason, static_cast<uint8_t>(StopReason::kNone));
  EXPECT_GT(safe.value().v_mps, 0.0);
}

TEST(SafetyStackTest, StaleLaserStops) {
  testing::SimStack s(testing::ScriptedDrive());
  ASSERT_TRUE(s.build_status.ok());
  s.executive.Run(150);
  auto safe = s.executive.bus().Peek<VelocityMsg>(kChannelSafeCmd);
  ASSERT_GT(safe.value().v_mps, 0.05);
  s.front_gate.open = false;
  s.rear_gate.open = false;
  int frames = 0;
  while (safe.value().stop_reason != static_cast<uint8_t>(StopReason::kStaleLaser) &&
         frames < 100) {
    s.executive.RunFrame();
    ++frames;
  }
  EXPECT_EQ(safe.value().v_mps, 0.0);
  // The last scan may be up to 100 ms old when the plug is pulled; stop within 0.3 s after it.
  EXPECT_GE(frames, 10);
  EXPECT_LE(frames, 16);
}

// Exploration with both lasers unplugged: the safety task stops the robot, the explorer holds,
// and after explore.fault_timeout_s it ends with the reason.
TEST(SafetyStackTest, ExplorationStopsOnADroppedLaserAndEndsWithTheReason) {
  app::Config config;
  config.explore.task.fault_timeout_s = 5.0;
  testing::SimStack s(config, {}, testing::EmptyRoom(), {}, nullptr, nullptr, true);
  ASSERT_TRUE(s.build_status.ok()) << s.build_status.message();
  ASSERT_NE(s.stack.explore(), nullptr);
  s.executive.Run(250);  // 5 s: exploring
  s.front_gate.open = false;
  s.rear_gate.open = false;
  s.executive.Run(50);  // 1 s: stopped
  auto safe = s.executive.bus().Peek<VelocityMsg>(kChannelSafeCmd);
  EXPECT_EQ(safe.value().v_mps, 0.0);
  EXPECT_EQ(safe.value().stop_reason, static_cast<uint8_t>(StopReason::kStaleLaser));
  EXPECT_FALSE(s.stack.explore()->status().finished);  // held, not yet given up
  s.executive.Run(300);                                // 6 s more
  const ExploreStatusMsg& st = s.stack.explore()->status();
  EXPECT_TRUE(st.finished);
  EXPECT_EQ(st.end, static_cast<uint8_t>(algorithms::ExploreEnd::kFault));
  EXPECT_GT(st.fault_steps, 0u);
  EXPECT_EQ(safe.value().v_mps, 0.0);
}

TEST(SafetyStackTest, WallAheadHoldsForwardSpeedWithoutCollision) {
  app::Config config;
  config.drive.straight_s = 60.0;  // drive straight at the wall 6 m away
  testing::SimStack s(testing::ScriptedDrive(config));
  ASSERT_TRUE(s.build_status.ok());
  s.executive.Run(2000);  // 40 s
  auto safe = s.executive.bus().Peek<VelocityMsg>(kChannelSafeCmd);
  EXPECT_EQ(safe.value().stop_reason, static_cast<uint8_t>(StopReason::kObstacle));
  EXPECT_EQ(s.sim.collisions(), 0);
  EXPECT_GT(s.sim.pose().x_m, 5.3);  // it got close: 6 m wall minus radius and margins
}

TEST(SafetyStackTest, OdometryFollowsGroundTruth) {
  testing::SimStack s(testing::ScriptedDrive());
  ASSERT_TRUE(s.build_status.ok());
  s.executive.Run(1000);  // 20 s of the scripted square
  auto odom = s.executive.bus().Peek<OdometryMsg>(kChannelOdom);
  ASSERT_TRUE(odom.has_value());
  const double err =
      std::hypot(odom.value().x_m - s.sim.pose().x_m, odom.value().y_m - s.sim.pose().y_m);
  EXPECT_LT(err, 0.15);  // wheel slip 1 %, gyro bias 0.05 deg/s
  EXPECT_GT(std::hypot(s.sim.pose().x_m, s.sim.pose().y_m), 0.3);  // it moved
}

}  // namespace
}  // namespace toponav::tasks
