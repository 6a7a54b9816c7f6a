#include "algorithms/localization/pose_ekf.h"

#include <Eigen/Dense>
#include <cmath>

namespace toponav::algorithms {

PoseEkf::PoseEkf(const PoseEkfParams& params) : params_(params) {}

void PoseEkf::Reset(const Pose2d& pose, const Eigen::Matrix3d& covariance) {
  x_ = {pose.x_m, pose.y_m, WrapAngle(pose.yaw_rad)};
  p_ = covariance;
}

bool PoseEkf::ValidCovariance(const Eigen::Matrix3d& r) const {
  if (!r.allFinite()) return false;
  for (int i = 0; i < 3; ++i) {
    if (!(r(i, i) > 0.0) || r(i, i) > params_.max_variance) return false;
  }
  // Positive definite: the Cholesky factorisation succeeds.
  Eigen::LLT<Eigen::Matrix3d> llt(0.5 * (r + r.transpose()));
  return llt.info() == Eigen::Success;
}

bool PoseEkf::Gate(bool outside) {
  if (!outside) {
    gated_run_ = 0;
    return false;
  }
  if (params_.reacquire_after > 0 && gated_run_ >= params_.reacquire_after) {
    gated_run_ = 0;
    ++reacquisitions_;
    return false;
  }
  ++gated_run_;
  ++gated_;
  return true;
}

EkfInput PoseEkf::Predict(double v_mps, double omega_radps, double dt_s) {
  if (!std::isfinite(v_mps) || !std::isfinite(omega_radps) || !std::isfinite(dt_s) || dt_s <= 0.0 ||
      dt_s > params_.max_dt_s) {
    ++invalid_;
    return EkfInput::kInvalid;
  }
  const double a = x_[2];
  const double ds = v_mps * dt_s, dyaw = omega_radps * dt_s;
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
  f(0, 2) = -ds * std::sin(a);
  f(1, 2) = ds * std::cos(a);
  x_[0] += ds * std::cos(a);
  x_[1] += ds * std::sin(a);
  x_[2] = WrapAngle(a + dyaw);
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  q(0, 0) = q(1, 1) = params_.q_xy_per_m * std::abs(ds) + params_.q_xy_per_s * dt_s;
  q(2, 2) = params_.q_yaw_per_rad * std::abs(dyaw) + params_.q_yaw_per_s * dt_s;
  p_ = f * p_ * f.transpose() + q;
  return EkfInput::kAccepted;
}

EkfInput PoseEkf::UpdatePose(const Pose2d& z, const Eigen::Matrix3d& r) {
  if (!std::isfinite(z.x_m) || !std::isfinite(z.y_m) || !std::isfinite(z.yaw_rad) ||
      !ValidCovariance(r)) {
    ++invalid_;
    return EkfInput::kInvalid;
  }
  Eigen::Vector3d y(z.x_m - x_[0], z.y_m - x_[1], WrapAngle(z.yaw_rad - x_[2]));
  Eigen::LDLT<Eigen::Matrix3d> s_ldlt(p_ + r);
  const double d2 = y.dot(s_ldlt.solve(y));
  const uint64_t reacquired = reacquisitions_;
  if (Gate(!std::isfinite(d2) || d2 > params_.gate_chi2)) return EkfInput::kGated;
  if (reacquisitions_ != reacquired) {
    for (int i = 0; i < 3; ++i) p_(i, i) += y[i] * y[i];
    s_ldlt.compute(p_ + r);
  }
  // K = P S^-1 (S symmetric): K^T = S^-1 P.
  const Eigen::Matrix3d k = s_ldlt.solve(p_).transpose();
  x_ += k * y;
  x_[2] = WrapAngle(x_[2]);
  const Eigen::Matrix3d i_k = Eigen::Matrix3d::Identity() - k;
  p_ = i_k * p_ * i_k.transpose() + k * r * k.transpose();
  p_ = 0.5 * (p_ + p_.transpose());
  ++fused_;
  return EkfInput::kAccepted;
}

EkfInput PoseEkf::UpdateYaw(double z_rad, double variance) {
  if (!std::isfinite(z_rad) || !(variance > 0.0) || variance > params_.max_variance) {
    ++invalid_;
    return EkfInput::kInvalid;
  }
  const double y = WrapAngle(z_rad - x_[2]);
  const uint64_t reacquired = reacquisitions_;
  if (Gate(y * y / (p_(2, 2) + variance) > 10.83)) return EkfInput::kGated;  // 1 dof, 99.9 %
  if (reacquisitions_ != reacquired) p_(2, 2) += y * y;
  const double s = p_(2, 2) + variance;
  const Eigen::Vector3d k = p_.col(2) / s;
  x_ += k * y;
  x_[2] = WrapAngle(x_[2]);
  Eigen::RowVector3d h(0.0, 0.0, 1.0);
  const Eigen::Matrix3d i_k = Eigen::Matrix3d::Identity() - k * h;
  p_ = i_k * p_ * i_k.transpose() + variance * k * k.transpose();
  p_ = 0.5 * (p_ + p_.transpose());
  ++fused_;
  return EkfInput::kAccepted;
}

}  // namespace toponav::algorithms
