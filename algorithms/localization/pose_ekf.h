// The pose EKF of thesis section 4.4, corrected per the errata.
//
// State x = (c_x, c_y, alpha), covariance P. Prediction (eq. 4.22) from the speed v and the yaw
// rate omega (wheel odometry and gyro):
//     x' = x + (v cos(alpha) dt, v sin(alpha) dt, omega dt)
//     F  = [[1, 0, -v sin(alpha) dt], [0, 1, v cos(alpha) dt], [0, 0, 1]]   (errata: eq. 4.23 is
//          printed transposed)
//     P' = F P F^T + Q,  Q = diag(q_xy_per_m |v dt| + q_xy_per_s dt (twice), q_yaw_per_rad
//          |omega dt| + q_yaw_per_s dt)
// Update with a direct pose measurement z (laser or camera) with covariance R (errata: eq. 4.25
// as printed is the identity):
//     y = z - x (heading wrapped to (-pi, pi]),  S = P + R,  K = P S^-1,
//     x = x + K y,  P = (I - K) P (I - K)^T + K R K^T  (Joseph form, then symmetrised).
// A measurement whose Mahalanobis distance y^T S^-1 y exceeds the gate (chi-square, 3 degrees of
// freedom) is counted and not fused. Inputs that are not finite, covariances that are not
// positive definite or absurdly large (the Kobuki's ROS driver publishes 1e308) and dt outside
// (0, max_dt] are refused and counted; the state is never poisoned.
//
// Beyond the thesis, re-acquisition: once the estimate has drifted, the gate would reject every
// absolute measurement for ever. After `reacquire_after` consecutive gated absolute measurements
// (0: never) the next one inflates P by its innovation (P_ii += y_i^2 for the components it
// measures), which brings it inside the gate, and is fused; reacquisitions() counts it.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct PoseEkfParams {
  double q_xy_per_m = 0.01;      // position noise variance per metre driven (m^2/m)
  double q_xy_per_s = 1e-6;      // and per second (m^2/s)
  double q_yaw_per_rad = 0.001;  // heading noise variance per radian turned (rad^2/rad)
  double q_yaw_per_s = 1e-6;     // and per second (rad^2/s)
  double gate_chi2 = 16.27;      // 3 dof, 99.9 %
  double max_variance = 1e6;     // a measurement variance above this is "unknown": refused
  double max_dt_s = 1.0;
  int reacquire_after = 0;  // consecutive gated absolute measurements before re-acquiring
};

// The config keys of PoseEkfParams (algorithms/param_table.h).
inline ParamRows<PoseEkfParams> PoseEkfParamRows() {
  static const ParamRow<PoseEkfParams> kRows[] = {
      {"localization.ekf_q_xy_per_m", &PoseEkfParams::q_xy_per_m, 0.0, 100.0, "m^2/m",
       "the EKF's position variance per metre driven"},
      {"localization.ekf_q_xy_per_s", &PoseEkfParams::q_xy_per_s, 0.0, 100.0, "m^2/s",
       "and per second"},
      {"localization.ekf_q_yaw_per_rad", &PoseEkfParams::q_yaw_per_rad, 0.0, 100.0, "rad^2/rad",
       "the EKF's heading variance per radian turned"},
      {"localization.ekf_q_yaw_per_s", &PoseEkfParams::q_yaw_per_s, 0.0, 100.0, "rad^2/s",
       "and per second"},
      {"localization.ekf_gate_chi2", &PoseEkfParams::gate_chi2, 0.1, 1e6, "",
       "the measurement gate (16.27: 3 dof, 99.9 %)"},
      {"localization.ekf_reacquire_after", &PoseEkfParams::reacquire_after, 0, 100000, "",
       "gated absolute fixes in a row before re-acquiring (0: never)"},
  };
  return kRows;
}

enum class EkfInput : uint8_t { kAccepted, kGated, kInvalid };

class PoseEkf {
 public:
  explicit PoseEkf(const PoseEkfParams& params = {});

  void Reset(const Pose2d& pose, const Eigen::Matrix3d& covariance);
  EkfInput Predict(double v_mps, double omega_radps, double dt_s);
  EkfInput UpdatePose(const Pose2d& z, const Eigen::Matrix3d& r);
  // A heading-only measurement (an absolute-heading IMU or the camera's heading).
  EkfInput UpdateYaw(double z_rad, double variance);

  Pose2d pose() const { return {x_[0], x_[1], x_[2]}; }
  const Eigen::Matrix3d& covariance() const { return p_; }
  uint64_t gated() const { return gated_; }
  uint64_t invalid() const { return invalid_; }
  uint64_t fused() const { return fused_; }
  uint64_t reacquisitions() const { return reacquisitions_; }

 private:
  bool ValidCovariance(const Eigen::Matrix3d& r) const;

  PoseEkfParams params_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d p_ = Eigen::Matrix3d::Identity() * 1e-6;
  uint64_t gated_ = 0, invalid_ = 0, fused_ = 0, reacquisitions_ = 0;
  int gated_run_ = 0;  // consecutive gated absolute measurements
  // True when the measurement is gated; false when it may be fused (inside the gate, or the run
  // of gated ones is long enough to re-acquire, after which P has been inflated).
  bool Gate(bool outside);
};

}  // namespace toponav::algorithms
