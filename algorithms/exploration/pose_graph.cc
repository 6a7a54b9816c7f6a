#include "algorithms/exploration/pose_graph.h"

#include <ceres/ceres.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace toponav::algorithms {
namespace {

// The residual of one constraint over the two nodes' (x, y, theta), weighted by its sigmas.
struct RelativePoseCost {
  RelativePoseCost(const Pose2d& z, const Eigen::Matrix3d& sqrt_info) : z_(z), s_(sqrt_info) {}
  template <typename T>
  bool operator()(const T* const a, const T* const b, T* r) const {
    using std::atan2;
    using std::cos;
    using std::sin;
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T c = cos(a[2]), s = sin(a[2]);
    const T ex = c * dx + s * dy - T(z_.x_m);
    const T ey = -s * dx + c * dy - T(z_.y_m);
    const T eyaw_raw = b[2] - a[2] - T(z_.yaw_rad);
    const T eyaw = atan2(sin(eyaw_raw), cos(eyaw_raw));  // wrapped to (-pi, pi]
    for (int i = 0; i < 3; ++i) {
      r[i] = T(s_(i, 0)) * ex + T(s_(i, 1)) * ey + T(s_(i, 2)) * eyaw;
    }
    return true;
  }
  Pose2d z_;
  Eigen::Matrix3d s_;
};

}  // namespace

Eigen::Matrix3d SqrtInformation(const Eigen::Matrix3d& covariance, double floor_m,
                                double floor_rad) {
  Eigen::Matrix3d c = 0.5 * (covariance + covariance.transpose());
  if (!c.allFinite()) c = Eigen::Matrix3d::Zero();
  c.diagonal() += Eigen::Vector3d(floor_m * floor_m, floor_m * floor_m, floor_rad * floor_rad);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  // A covariance that is not positive semi-definite (bad input) weighs no more than the floor.
  const double least = std::max(std::min(floor_m * floor_m, floor_rad * floor_rad), 1e-12);
  const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(least);
  return lambda.cwiseSqrt().cwiseInverse().asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Matrix3d SqrtInformation(double sigma_m, double sigma_rad) {
  return Eigen::Vector3d(1.0 / sigma_m, 1.0 / sigma_m, 1.0 / sigma_rad).asDiagonal();
}

PoseGraphResult OptimizePoseGraph(std::span<Pose2d> poses,
                                  std::span<const PoseConstraint> constraints,
                                  const PoseGraphParams& params) {
  PoseGraphResult result;
  if (poses.size() < 2) {
    result.ok = true;
    return result;
  }
  std::vector<double> x(poses.size() * 3);
  for (size_t i = 0; i < poses.size(); ++i) {
    x[3 * i] = poses[i].x_m;
    x[3 * i + 1] = poses[i].y_m;
    x[3 * i + 2] = poses[i].yaw_rad;
  }
  ceres::Problem problem;
  for (const PoseConstraint& c : constraints) {
    if (c.from >= poses.size() || c.to >= poses.size() || c.from == c.to) continue;
    if (!c.sqrt_info.allFinite()) continue;
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseCost, 3, 3, 3>(
        new RelativePoseCost(c.relative, c.sqrt_info));
    ceres::LossFunction* loss = c.robust ? new ceres::HuberLoss(params.huber_sigmas) : nullptr;
    problem.AddResidualBlock(cost, loss, &x[3 * c.from], &x[3 * c.to]);
  }
  if (!problem.HasParameterBlock(&x[0])) {
    result.ok = true;  // node 0 is in no constraint: nothing is anchored to it
    return result;
  }
  problem.SetParameterBlockConstant(&x[0]);
  ceres::Solver::Options options;
  options.linear_solver_type =
      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE) ||
              ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)
          ? ceres::SPARSE_NORMAL_CHOLESKY
          : ceres::DENSE_QR;
  options.max_num_iterations = params.max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  result.iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.ok = summary.IsSolutionUsable() && summary.final_cost <= summary.initial_cost;
  if (!result.ok) return result;
  for (size_t i = 0; i < poses.size(); ++i) {
    poses[i] = {x[3 * i], x[3 * i + 1], WrapAngle(x[3 * i + 2])};
  }
  return result;
}

}  // namespace toponav::algorithms
