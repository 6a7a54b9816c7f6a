#include "algorithms/safety/velocity_governor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace toponav::algorithms {
namespace {

GovernorInput Fresh(double v, double w) {
  GovernorInput in;
  in.cmd_v_mps = v;
  in.cmd_omega_radps = w;
  in.cmd_age_s = 0.0;
  in.base_age_s = 0.0;
  in.laser_age_s = 0.0;
  return in;
}

TEST(VelocityGovernorTest, FollowsWithAccelerationLimits) {
  GovernorLimits l;
  GovernorOutput out = GovernVelocity(Fresh(0.5, 2.0), {}, l, 0.02);
  EXPECT_NEAR(out.v_mps, 0.01, 1e-12);        // 0.5 m/s^2 * 20 ms
  EXPECT_NEAR(out.omega_radps, 0.07, 1e-12);  // 3.5 rad/s^2 * 20 ms
  EXPECT_EQ(out.reason, StopReason::kNone);
}

TEST(VelocityGovernorTest, ClampsToSpeedLimits) {
  GovernorLimits l;
  GovernorOutput prev{0.69, 3.1, StopReason::kNone};
  GovernorOutput out = GovernVelocity(Fresh(5.0, 50.0), prev, l, 0.02);
  EXPECT_DOUBLE_EQ(out.v_mps, l.max_speed_mps);
  EXPECT_DOUBLE_EQ(out.omega_radps, l.max_yaw_rate_radps);
}

TEST(VelocityGovernorTest, HazardStopsAtOnce) {
  GovernorLimits l;
  GovernorInput in = Fresh(0.5, 0.0);
  in.hazard = true;
  GovernorOutput out = GovernVelocity(in, {0.5, 0.3, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.v_mps, 0.0);
  EXPECT_EQ(out.omega_radps, 0.0);
  EXPECT_EQ(out.reason, StopReason::kHazard);
}

TEST(VelocityGovernorTest, StaleCommandRampsDownStaleBaseStopsAtOnce) {
  GovernorLimits l;
  GovernorInput in = Fresh(0.5, 0.0);
  in.cmd_age_s = 0.61;
  GovernorOutput out = GovernVelocity(in, {0.5, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.reason, StopReason::kStaleCommand);
  EXPECT_NEAR(out.v_mps, 0.49, 1e-12);
  in = Fresh(0.5, 0.0);
  in.base_age_s = 0.12;
  out = GovernVelocity(in, {0.5, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.reason, StopReason::kStaleBase);
  EXPECT_EQ(out.v_mps, 0.0);
}

TEST(VelocityGovernorTest, StaleLaserStopsAtOnceUnlessLasersAreNotRequired) {
  GovernorLimits l;
  GovernorInput in = Fresh(0.5, 0.0);
  in.laser_age_s = 0.31;
  GovernorOutput out = GovernVelocity(in, {0.4, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.reason, StopReason::kStaleLaser);
  EXPECT_EQ(out.v_mps, 0.0);
  l.require_laser = false;
  out = GovernVelocity(in, {0.4, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.reason, StopReason::kNone);
}

TEST(VelocityGovernorTest, ObstacleAheadBrakesWithinMarginPlusBrakingDistance) {
  GovernorLimits l;  // a = 0.5 m/s^2, margin 0.08 m: at 0.3 m/s brake below 0.08 + 0.09 m
  GovernorInput in = Fresh(0.3, 0.5);
  in.front_clearance_m = 0.18;
  GovernorOutput out = GovernVelocity(in, {0.3, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.reason, StopReason::kNone);
  in.front_clearance_m = 0.16;
  out = GovernVelocity(in, {0.3, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.reason, StopReason::kObstacle);
  EXPECT_NEAR(out.v_mps, 0.29, 1e-12);  // braking at the limit
  EXPECT_GT(out.omega_radps, 0.0);      // turning away stays allowed
  in.cmd_v_mps = -0.1;                  // and so does backing off
  out = GovernVelocity(in, {0.0, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_LT(out.v_mps, 0.0);
}

TEST(VelocityGovernorTest, FrontClearanceSeesOnlyTheCorridorAhead) {
  const float xs[] = {1.0F, 0.5F, -0.3F, 0.4F};
  const float ys[] = {0.0F, 0.5F, 0.0F, 0.1F};
  // (0.4, 0.1): inside the corridor; the round front reaches sqrt(0.177^2 - 0.1^2) ahead.
  EXPECT_NEAR(FrontClearance(xs, ys, 4, 0.177, 0.03), 0.4 - std::sqrt(0.177 * 0.177 - 0.01), 1e-6);
  EXPECT_GT(FrontClearance(xs, ys, 0, 0.177, 0.03), 1e8);
}

TEST(VelocityGovernorTest, NaNCommandIsRefused) {
  GovernorLimits l;
  GovernorOutput out =
      GovernVelocity(Fresh(std::nan(""), 0.0), {0.2, 0.0, StopReason::kNone}, l, 0.02);
  EXPECT_EQ(out.reason, StopReason::kInvalidCommand);
  EXPECT_TRUE(std::isfinite(out.v_mps));
  EXPECT_LT(out.v_mps, 0.2);
}

}  // namespace
}  // namespace toponav::algorithms
