// ekf alone: predicts with the odometry increments, fuses each new fix once, and reports
// degraded after 5 s without one.
#include "tasks/localization/ekf_task.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

PoseFixMsg Fix(double x_m, double y_m, double yaw_rad, double sigma_m) {
  PoseFixMsg f;
  f.x_m = x_m;
  f.y_m = y_m;
  f.yaw_rad = yaw_rad;
  f.covariance = {sigma_m * sigma_m, 0, 0, 0, sigma_m * sigma_m, 0, 0, 0, 1e-4};
  return f;
}

TEST(EkfTask, OdometryMovesThePoseInTheMapFrame) {
  EkfTask task({2.0, 1.0, M_PI / 2.0}, 0.02);
  TaskHarness h(&task, "ekf");
  auto odom = h.Input<OdometryMsg>(kChannelOdom);
  for (int64_t f = 0; f <= 50; ++f) {  // 0.5 m forward in the odom frame
    odom.Publish({0.01 * static_cast<double>(f), 0.0, 0.0, 0.5, 0.0}, TaskHarness::At(f));
    (void)h.Step(f);
  }
  const MapPoseMsg& p = h.Output<MapPoseMsg>(kChannelMapPose).value();
  EXPECT_NEAR(p.x_m, 2.0, 1e-6);  // the map frame's start faces +y
  EXPECT_NEAR(p.y_m, 1.5, 1e-6);
  EXPECT_NEAR(p.yaw_rad, M_PI / 2.0, 1e-9);
}

TEST(EkfTask, FixIsFusedOnceAndPullsThePose) {
  EkfTask task({0.0, 0.0, 0.0}, 0.02);
  TaskHarness h(&task, "ekf");
  auto odom = h.Input<OdometryMsg>(kChannelOdom);
  auto laser = h.Input<PoseFixMsg>(kChannelLaserFix);
  h.Input<PoseFixMsg>(kChannelCameraFix);
  odom.Publish({}, TaskHarness::At(0));
  laser.Publish(Fix(0.02, 0.0, 0.0, 0.005), TaskHarness::At(0));
  (void)h.Step(0);
  (void)h.Step(1);  // the same fix again: not fused twice
  const MapPoseMsg& p = h.Output<MapPoseMsg>(kChannelMapPose).value();
  EXPECT_EQ(p.fused, 1U);
  EXPECT_GT(p.x_m, 0.01);  // a 5 mm fix against a 1 cm prior: most of the way
  EXPECT_LT(p.var_x, 1e-4);
  EXPECT_FALSE(p.degraded);
}

TEST(EkfTask, DegradedAfterFiveSecondsWithoutAFix) {
  EkfTask task({0.0, 0.0, 0.0}, 0.02);
  TaskHarness h(&task, "ekf");
  EXPECT_EQ(h.Step(250), exec::StepStatus::kOk);  // 5.0 s: not yet
  EXPECT_EQ(h.Step(251), exec::StepStatus::kDegraded);
  EXPECT_TRUE(h.Output<MapPoseMsg>(kChannelMapPose).value().degraded);
}

// RViz's 2D Pose Estimate: a new initial pose resets the filter to it, once, with its variances.
TEST(EkfTask, AnOperatorInitialPoseResetsTheFilterOnce) {
  EkfTask task({0.0, 0.0, 0.0}, 0.02);
  task.TakeOperatorPoses();
  TaskHarness h(&task, "ekf");
  ASSERT_TRUE(h.wire_status.ok());
  auto odom = h.Input<OdometryMsg>(kChannelOdom);
  auto op = h.Input<OperatorMsg>(kChannelOperator);
  odom.Publish({0.0, 0.0, 0.0, 0.0, 0.0}, TaskHarness::At(0));
  op.Publish(OperatorMsg{}, TaskHarness::At(0));
  (void)h.Step(0);
  OperatorMsg m;
  m.poses = 1;
  m.pose_x_m = 3.0;
  m.pose_y_m = -2.0;
  m.pose_yaw_rad = 1.0;
  m.pose_var_x = 0.25;
  m.pose_var_y = 0.0;  // raised to the floor
  m.pose_var_yaw = 0.05;
  op.Publish(m, TaskHarness::At(1));
  odom.Publish({0.0, 0.0, 0.0, 0.0, 0.0}, TaskHarness::At(1));
  (void)h.Step(1);
  const MapPoseMsg p = h.Output<MapPoseMsg>(kChannelMapPose).value();
  EXPECT_NEAR(p.x_m, 3.0, 1e-9);
  EXPECT_NEAR(p.y_m, -2.0, 1e-9);
  EXPECT_NEAR(p.yaw_rad, 1.0, 1e-9);
  EXPECT_NEAR(p.var_x, 0.25, 1e-6);  // plus one prediction's process noise
  EXPECT_NEAR(p.var_y, EkfTask::kMinResetVariance, 1e-6);
  EXPECT_EQ(task.resets(), 1U);
  EXPECT_EQ(p.restarts, 1U);  // laser_loc's anchoring starts over
  // The same count again does not reset: odometry moves the pose on from there.
  odom.Publish({0.1, 0.0, 0.0, 0.0, 0.0}, TaskHarness::At(2));
  (void)h.Step(2);
  const MapPoseMsg q = h.Output<MapPoseMsg>(kChannelMapPose).value();
  EXPECT_NEAR(q.x_m, 3.0 + 0.1 * std::cos(1.0), 1e-6);
  EXPECT_EQ(task.resets(), 1U);
  EXPECT_EQ(q.restarts, 1U);
}

}  // namespace
}  // namespace toponav::tasks
