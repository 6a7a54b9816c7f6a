// The pose EKF of section 4.4 with the errata fixes (eqs. 4.23, 4.25, the heading wrap).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <vector>

#include "algorithms/localization/ceres_refine.h"
#include "algorithms/localization/pose_ekf.h"
#include "algorithms/localization/scan_matcher.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/room_scan.h"

namespace toponav::algorithms {
namespace {

TEST(PoseEkfTest, PredictionUsesTheCorrectedJacobianOfEquation423) {
  PoseEkf ekf;
  Eigen::Matrix3d p0;
  p0 << 0.04, 0.01, 0.002, 0.01, 0.09, -0.003, 0.002, -0.003, 0.01;
  const Pose2d x0{1.0, 2.0, 0.7};
  ekf.Reset(x0, p0);
  const double v = 0.5, w = 0.2, dt = 0.1;
  ASSERT_EQ(ekf.Predict(v, w, dt), EkfInput::kAccepted);
  // F from the errata: [[1, 0, -v sin(a) dt], [0, 1, v cos(a) dt], [0, 0, 1]].
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -v * std::sin(0.7) * dt;
  f(1, 2) = v * std::cos(0.7) * dt;
  const Eigen::Matrix3d expected_without_q = f * p0 * f.transpose();
  const Eigen::Matrix3d q = ekf.covariance() - expected_without_q;
  // What is left is the diagonal process noise only (the printed, transposed F would leave
  // off-diagonal terms here).
  EXPECT_NEAR(q(0, 2), 0.0, 1e-12);
  EXPECT_NEAR(q(1, 2), 0.0, 1e-12);
  EXPECT_NEAR(q(0, 1), 0.0, 1e-12);
  EXPECT_GT(q(0, 0), 0.0);
  EXPECT_NEAR(ekf.pose().x_m, 1.0 + v * std::cos(0.7) * dt, 1e-12);
}

TEST(PoseEkfTest, GainIsPTimesInverseOfPPlusRAndHeadingInnovationWraps) {
  PoseEkf ekf;
  ekf.Reset({0.0, 0.0, M_PI - 0.01}, Eigen::Matrix3d::Identity() * 0.01);
  // Equal covariances: the update lands halfway (K = P (P + R)^-1 = I / 2, errata eq. 4.25).
  ASSERT_EQ(ekf.UpdatePose({0.2, -0.1, -M_PI + 0.03}, Eigen::Matrix3d::Identity() * 0.01),
            EkfInput::kAccepted);
  EXPECT_NEAR(ekf.pose().x_m, 0.1, 1e-12);
  EXPECT_NEAR(ekf.pose().y_m, -0.05, 1e-12);
  // The heading innovation is +0.04 across the +-pi seam, not -2 pi + 0.04.
  EXPECT_NEAR(WrapAngle(ekf.pose().yaw_rad - (M_PI + 0.01)), 0.0, 1e-12);
  EXPECT_NEAR(ekf.covariance()(0, 0), 0.005, 1e-12);
}

TEST(PoseEkfTest, OutliersAreGatedAndAbsurdInputsRefusedWithoutPoisoningTheState) {
  PoseEkf ekf;
  ekf.Reset({1.0, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 0.01);
  EXPECT_EQ(ekf.UpdatePose({5.0, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 0.01), EkfInput::kGated);
  EXPECT_EQ(ekf.gated(), 1u);
  EXPECT_EQ(ekf.UpdatePose({1.1, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 1e308),
            EkfInput::kInvalid);  // the Kobuki driver's "unknown"
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ekf.UpdatePose({nan, 1.0, 0.0}, Eigen::Matrix3d::Identity() * 0.01),
            EkfInput::kInvalid);
  Eigen::Matrix3d not_pd = Eigen::Matrix3d::Identity() * 0.01;
  not_pd(0, 1) = not_pd(1, 0) = 0.5;
  EXPECT_EQ(ekf.UpdatePose({1.1, 1.0, 0.0}, not_pd), EkfInput::kInvalid);
  EXPECT_EQ(ekf.Predict(nan, 0.0, 0.02), EkfInput::kInvalid);
  EXPECT_EQ(ekf.Predict(0.1, 0.0, -0.02), EkfInput::kInvalid);
  EXPECT_EQ(ekf.invalid(), 5u);
  EXPECT_DOUBLE_EQ(ekf.pose().x_m, 1.0);
  EXPECT_TRUE(ekf.covariance().allFinite());
  EXPECT_DOUBLE_EQ(ekf.covariance()(0, 0), 0.01);
}

}  // namespace
}  // namespace toponav::algorithms

namespace toponav::algorithms {
namespace {

// An absolute heading that starts far from the estimate (an IMU whose yaw is 2 rad off the
// odometry's): without re-acquisition the gate rejects it for ever; with it, the filter follows
// after `reacquire_after` gated ones, once, and then fuses normally.
TEST(PoseEkfTest, ReacquiresAfterARunOfGatedHeadingsAndCountsIt) {
  for (const int after : {0, 10}) {
    PoseEkfParams p;
    p.reacquire_after = after;
    PoseEkf ekf(p);
    ekf.Reset({0.0, 0.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-6);
    int gated = 0;
    for (int i = 0; i < 50; ++i) {
      (void)ekf.Predict(0.2, 0.0, 0.02);
      if (ekf.UpdateYaw(2.0, 1e-4) == EkfInput::kGated) ++gated;
    }
    if (after == 0) {
      EXPECT_EQ(gated, 50);
      EXPECT_NEAR(ekf.pose().yaw_rad, 0.0, 1e-9);
      EXPECT_EQ(ekf.reacquisitions(), 0U);
    } else {
      EXPECT_EQ(gated, 10);
      EXPECT_EQ(ekf.reacquisitions(), 1U);
      EXPECT_NEAR(ekf.pose().yaw_rad, 2.0, 0.02);
      EXPECT_LT(ekf.covariance()(2, 2), 1e-3);  // settled again, not left inflated
    }
  }
}

TEST(PoseEkfTest, ReacquiresAPoseAndAnAcceptedFixResetsTheRun) {
  PoseEkfParams p;
  p.reacquire_after = 3;
  PoseEkf ekf(p);
  ekf.Reset({0.0, 0.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-6);
  const Eigen::Matrix3d r = Eigen::Matrix3d::Identity() * 1e-4;
  EXPECT_EQ(ekf.UpdatePose({5.0, 0.0, 0.0}, r), EkfInput::kGated);
  EXPECT_EQ(ekf.UpdatePose({5.0, 0.0, 0.0}, r), EkfInput::kGated);
  EXPECT_EQ(ekf.UpdatePose({0.0, 0.0, 0.0}, r), EkfInput::kAccepted);  // the run starts over
  for (int i = 0; i < 3; ++i) EXPECT_EQ(ekf.UpdatePose({5.0, 0.0, 0.0}, r), EkfInput::kGated);
  EXPECT_EQ(ekf.UpdatePose({5.0, 0.0, 0.0}, r), EkfInput::kAccepted);
  EXPECT_EQ(ekf.reacquisitions(), 1U);
  EXPECT_NEAR(ekf.pose().x_m, 5.0, 0.05);
}

}  // namespace
}  // namespace toponav::algorithms
