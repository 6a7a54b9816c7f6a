// Pose graph optimization over the explored map's nodes (issue 13, item 5; beyond the thesis,
// which keeps odometry between vantage points): node poses x_i = (t_i, theta_i) in the map frame,
// constraints z_ij = (t_ij, theta_ij) measured by laser pose correction (or odometry) between two
// nodes. Minimizes, with node 0 held fixed,
//
//   sum_ij rho( || S_ij [ R(theta_i)^T (t_j - t_i) - t_ij ;  wrap(theta_j - theta_i - theta_ij) ]
//   ||^2 )
//
// where S_ij^T S_ij = Sigma_ij^-1, the constraint's information: for a laser match its covariance
// (scan_matcher.h) plus a floor, so that a match sliding along a corridor constrains only across
// it; for odometry diag(sigma_m^2, sigma_m^2, sigma_rad^2). rho is the Huber loss on constraints
// marked robust (the loop closures, one of which may be a wrong match) and the identity on the
// others (the chain). Solved with Ceres (Levenberg-Marquardt, sparse normal Cholesky, one
// thread, so the same input gives the same output). This allocates (Ceres does): the explore task
// runs it on its worker thread and takes the result at a fixed later release.
#pragma once

#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

struct PoseConstraint {
  uint32_t from = 0, to = 0;
  Pose2d relative;                                          // `to` in the frame of `from`
  Eigen::Matrix3d sqrt_info = Eigen::Matrix3d::Identity();  // S: residual = S * error
  bool robust = false;                                      // Huber loss: a loop closure
};

// S with S^T S = (covariance + diag(floor_m^2, floor_m^2, floor_rad^2))^-1.
Eigen::Matrix3d SqrtInformation(const Eigen::Matrix3d& covariance, double floor_m,
                                double floor_rad);
// S = diag(1/sigma_m, 1/sigma_m, 1/sigma_rad).
Eigen::Matrix3d SqrtInformation(double sigma_m, double sigma_rad);

struct PoseGraphParams {
  int max_iterations = 50;
  double huber_sigmas = 2.0;  // the Huber loss bends at this many sigmas of residual
};

struct PoseGraphResult {
  bool ok = false;  // the solver converged or stopped on iterations with a lower cost
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

// Optimizes `poses` in place. Constraints naming a node out of range are ignored.
PoseGraphResult OptimizePoseGraph(std::span<Pose2d> poses,
                                  std::span<const PoseConstraint> constraints,
                                  const PoseGraphParams& params = {});

}  // namespace toponav::algorithms
