// explore alone: its first base point in a room (a node, a goal handed to nav as a route), no
// input without odometry and a scan, and the end on a laser that stays stale.
#include "tasks/explore/explore_task.h"

#include <gtest/gtest.h>

#include "algorithms/exploration/vantage_explorer.h"
#include "tests/support/room_scan.h"
#include "tests/support/room_scan_msg.h"
#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using algorithms::ExploreEnd;
using algorithms::Pose2d;
using testing::TaskHarness;

struct ExploreRig {
  explicit ExploreRig(const ExploreTaskParams& p = {}) : task(p) {}
  ExploreTask task;
  TaskHarness h{&task, "explore"};
  exec::Writer<OdometryMsg> odom = h.Input<OdometryMsg>(kChannelOdom);
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Writer<NavStatusMsg> nav = h.Input<NavStatusMsg>(kChannelNav);
  exec::Reader<RouteMsg> route = h.Output<RouteMsg>(kChannelRoute);
  exec::Reader<ExploreStatusMsg> status = h.Output<ExploreStatusMsg>(kChannelExplore);
  // The robot standing at `pose` (odometry = the room's frame) with a fresh scan, at frame f.
  void Stand(const Pose2d& pose, int64_t f, bool fresh = true) {
    OdometryMsg o;
    o.x_m = pose.x_m;
    o.y_m = pose.y_m;
    o.yaw_rad = pose.yaw_rad;
    odom.Publish(o, TaskHarness::At(f));
    scan.Publish(testing::RoomScanMsg(pose, fresh), TaskHarness::At(f));
  }
};

TEST(ExploreTask, WithoutOdometryAndAScanItWaitsAndSaysSo) {
  ExploreRig r;
  EXPECT_EQ(r.h.Step(0), exec::StepStatus::kNoInput);
  ASSERT_TRUE(r.status.has_value());  // the status is published all the same
  EXPECT_FALSE(r.status.value().finished);
  EXPECT_FALSE(r.route.has_value());
}

// At rest in the room: after settle_s it takes its first base point (a node of the map, placed
// where the robot stands) and hands nav a goal inside the room.
TEST(ExploreTask, TheFirstBasePointIsANodeAndAGoalForNav) {
  ExploreRig r;
  const Pose2d here{0.0, 0.0, 0.0};
  int64_t f = 0;
  for (; f < 200 && !r.route.has_value(); ++f) {
    r.Stand(here, f);
    EXPECT_EQ(r.h.Step(f), exec::StepStatus::kOk) << f;
  }
  ASSERT_TRUE(r.route.has_value()) << "no goal after " << f << " steps";
  EXPECT_GE(TaskHarness::At(f), exec::Seconds(ExploreTaskParams{}.vantage.settle_s));
  const RouteMsg& goal = r.route.value();
  ASSERT_EQ(goal.count, 1u);
  EXPECT_GT(std::hypot(goal.x_m[0] - here.x_m, goal.y_m[0] - here.y_m), 0.3);
  // Inside the L-shaped room (x in [-2, 6], y in [-2, 4]).
  EXPECT_GT(goal.x_m[0], -2.0);
  EXPECT_LT(goal.x_m[0], 6.0);
  EXPECT_GT(goal.y_m[0], -2.0);
  EXPECT_LT(goal.y_m[0], 4.0);
  for (int k = 0; k < 20 && r.status.value().nodes == 0; ++k, ++f) {
    r.Stand(here, f);
    (void)r.h.Step(f);  // the node's matches finish over the next steps
  }
  EXPECT_EQ(r.status.value().bases, 1u);
  EXPECT_EQ(r.status.value().nodes, 1u);
  EXPECT_NEAR(r.status.value().node_x_m, here.x_m, 0.05);
  EXPECT_FALSE(r.status.value().finished);
}

// A laser that stops: the task holds (degraded) and, after fault_timeout_s, ends with the reason
// and a stop for nav.
TEST(ExploreTask, AStaleScanHoldsThenEndsWithTheFault) {
  ExploreTaskParams p;
  p.fault_timeout_s = 1.0;
  ExploreRig r(p);
  int64_t f = 0;
  for (; f < 80; ++f) {  // 1.6 s of stale scans at 20 ms
    r.Stand({0.0, 0.0, 0.0}, f, /*fresh=*/false);
    const exec::StepStatus s = r.h.Step(f);
    if (r.status.value().finished) break;
    EXPECT_EQ(s, exec::StepStatus::kDegraded) << f;
  }
  ASSERT_TRUE(r.status.value().finished);
  EXPECT_EQ(r.status.value().end, static_cast<uint8_t>(ExploreEnd::kFault));
  EXPECT_GE(TaskHarness::At(f), exec::Seconds(1.0));
  EXPECT_GT(r.status.value().fault_steps, 40u);
  ASSERT_TRUE(r.route.has_value());
  EXPECT_EQ(r.route.value().count, 0u);  // a stop
}

}  // namespace
}  // namespace toponav::tasks
