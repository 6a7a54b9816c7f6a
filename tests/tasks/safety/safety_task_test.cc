// safety alone: passes a fresh command within the limits, stops on a hazard, on stale base
// feedback and on a stale scan, and holds the forward speed near an obstacle ahead.
#include "tasks/safety/safety_task.h"

#include <gtest/gtest.h>

#include "algorithms/safety/velocity_governor.h"
#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using algorithms::StopReason;
using testing::TaskHarness;

struct SafetyRig {
  SafetyTask task{algorithms::GovernorLimits{}, 0.02, 0.18};
  TaskHarness h{&task, "safety"};
  exec::Writer<VelocityMsg> cmd = h.Input<VelocityMsg>(kChannelCmdVel);
  exec::Writer<BaseStateMsg> base = h.Input<BaseStateMsg>(kChannelBaseState);
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);

  // Everything fresh at `frame`; `obstacle_x_m` > 0 puts one scan point straight ahead.
  void Feed(int64_t frame, double v, const BaseStateMsg& state = {}, double obstacle_x_m = 0.0) {
    cmd.Publish({v, 0.0, 0}, TaskHarness::At(frame));
    base.Publish(state, TaskHarness::At(frame));
    ScanMsg s;
    if (obstacle_x_m > 0.0) {
      s.count = 1;
      s.x_m[0] = static_cast<float>(obstacle_x_m);
    }
    scan.Publish(s, TaskHarness::At(frame));
  }
  const VelocityMsg& out() const { return h.Output<VelocityMsg>(kChannelSafeCmd).value(); }
};

TEST(SafetyTask, FreshCommandRampsUpWithinTheAccelerationLimit) {
  SafetyRig r;
  for (int64_t f = 0; f < 100; ++f) {
    r.Feed(f, 0.3);
    EXPECT_EQ(r.h.Step(f), exec::StepStatus::kOk);
  }
  EXPECT_NEAR(r.out().v_mps, 0.3, 1e-9);
  EXPECT_EQ(r.out().stop_reason, static_cast<uint8_t>(StopReason::kNone));
}

TEST(SafetyTask, HazardStopsInTheSameFrame) {
  SafetyRig r;
  for (int64_t f = 0; f < 100; ++f) {
    r.Feed(f, 0.3);
    (void)r.h.Step(f);
  }
  BaseStateMsg bump;
  bump.bumper = 1;
  r.Feed(100, 0.3, bump);
  EXPECT_EQ(r.h.Step(100), exec::StepStatus::kDegraded);
  EXPECT_EQ(r.out().v_mps, 0.0);
  EXPECT_EQ(r.out().stop_reason, static_cast<uint8_t>(StopReason::kHazard));
}

TEST(SafetyTask, StaleBaseAndStaleScanStop) {
  SafetyRig r;
  r.Feed(0, 0.2);
  (void)r.h.Step(0);
  r.cmd.Publish({0.2, 0.0, 0}, TaskHarness::At(10));
  r.scan.Publish(ScanMsg{}, TaskHarness::At(10));
  (void)r.h.Step(10);  // base feedback 0.2 s old
  EXPECT_EQ(r.out().stop_reason, static_cast<uint8_t>(StopReason::kStaleBase));
  EXPECT_EQ(r.out().v_mps, 0.0);
  r.cmd.Publish({0.2, 0.0, 0}, TaskHarness::At(30));
  r.base.Publish(BaseStateMsg{}, TaskHarness::At(30));
  (void)r.h.Step(30);  // scan 0.4 s old
  EXPECT_EQ(r.out().stop_reason, static_cast<uint8_t>(StopReason::kStaleLaser));
}

TEST(SafetyTask, ObstacleAheadHoldsForwardSpeedAtZero) {
  SafetyRig r;
  for (int64_t f = 0; f < 20; ++f) {
    r.Feed(f, 0.3, {}, 0.20);  // 2 cm in front of the 0.18 m radius
    (void)r.h.Step(f);
  }
  EXPECT_EQ(r.out().v_mps, 0.0);
  EXPECT_EQ(r.out().stop_reason, static_cast<uint8_t>(StopReason::kObstacle));
}

}  // namespace
}  // namespace toponav::tasks
