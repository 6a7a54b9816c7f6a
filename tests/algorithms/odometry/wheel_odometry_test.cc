#include "algorithms/odometry/wheel_odometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace toponav::algorithms {
namespace {

TEST(WheelOdometryTest, TickDeltaAcrossWrap) {
  EXPECT_EQ(WheelOdometry::TickDelta(4, 65530), 10);  // protocols.md: +10 ticks = 0.85 mm
  EXPECT_EQ(WheelOdometry::TickDelta(65530, 4), -10);
  EXPECT_EQ(WheelOdometry::TickDelta(100, 100), 0);
}

TEST(WheelOdometryTest, StraightAndWrap) {
  WheelOdometryParams p;
  p.use_gyro_heading = false;
  WheelOdometry odo(p);
  odo.Update(65530, 65530, std::nullopt, 0.0);
  const auto& e = odo.Update(4, 4, std::nullopt, 0.02);
  EXPECT_NEAR(e.pose.x_m, 10 * p.m_per_tick, 1e-12);
  EXPECT_NEAR(e.pose.y_m, 0.0, 1e-12);
  EXPECT_NEAR(e.v_mps, 10 * p.m_per_tick / 0.02, 1e-9);
}

TEST(WheelOdometryTest, PureRotationFromWheelsAndFromGyro) {
  WheelOdometryParams p;
  p.use_gyro_heading = false;
  WheelOdometry wheels(p);
  wheels.Update(1000, 1000, std::nullopt, 0.0);
  const int ticks = 100;
  const auto& e = wheels.Update(1000 - ticks, 1000 + ticks, std::nullopt, 0.1);
  EXPECT_NEAR(e.pose.yaw_rad, 2 * ticks * p.m_per_tick / p.wheel_base_m, 1e-12);
  EXPECT_NEAR(e.pose.x_m, 0.0, 1e-12);

  p.use_gyro_heading = true;
  WheelOdometry gyro(p);
  gyro.Update(0, 0, 3.0, 0.0);                   // heading relative to the first gyro reading
  const auto& g = gyro.Update(0, 0, -3.0, 0.1);  // crossed +-pi: +0.283 rad
  EXPECT_NEAR(g.pose.yaw_rad, 2 * M_PI - 6.0, 1e-12);
}

}  // namespace
}  // namespace toponav::algorithms
