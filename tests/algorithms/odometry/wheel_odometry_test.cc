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

// A gyro with a constant bias, read as the Kobuki reports it (centidegrees): 10 s at rest, then
// 60 s of driving straight ahead. The heading must hold within what the rest period's
// quantization leaves (a 0.01 deg step over 9.7 s of rest), while without the estimate it turns by
// bias * time.
double HeadingAfterRestThenDrive(double tau_s, double* bias_out) {
  WheelOdometryParams p;
  p.gyro_bias_tau_s = tau_s;
  WheelOdometry odo(p);
  const double bias_radps = 0.05 * M_PI / 180.0, dt_s = 0.02;
  double truth_gyro_rad = 0.0;
  uint16_t ticks = 0;
  auto reported = [&] { return std::round(truth_gyro_rad * 18000.0 / M_PI) * M_PI / 18000.0; };
  odo.Update(ticks, ticks, reported(), 0.0);
  for (int k = 0; k < 500; ++k) {  // at rest
    truth_gyro_rad += bias_radps * dt_s;
    odo.Update(ticks, ticks, reported(), dt_s);
  }
  for (int k = 0; k < 3000; ++k) {  // straight ahead, 0.3 m/s
    truth_gyro_rad += bias_radps * dt_s;
    ticks = static_cast<uint16_t>(ticks + 70);
    odo.Update(ticks, ticks, reported(), dt_s);
  }
  *bias_out = odo.gyro_bias_radps();
  return odo.estimate().pose.yaw_rad;
}

TEST(WheelOdometryTest, TheGyroBiasIsLearnedAtRestAndTakenOut) {
  double bias = 0.0;
  const double with = HeadingAfterRestThenDrive(60.0, &bias);
  EXPECT_NEAR(bias, 0.05 * M_PI / 180.0, 0.1 * 0.05 * M_PI / 180.0);
  // The rest ends with the heading it began: up to one 0.01 deg step plus 60 s of the residual.
  EXPECT_LT(std::abs(with), 0.01 * M_PI / 180.0 + 60.0 * 0.1 * 0.05 * M_PI / 180.0);
  const double without = HeadingAfterRestThenDrive(0.0, &bias);
  EXPECT_EQ(bias, 0.0);
  EXPECT_NEAR(without, 70.0 * 0.05 * M_PI / 180.0, 0.01 * M_PI / 180.0);
}

}  // namespace
}  // namespace toponav::algorithms
