#include "algorithms/localization/ceres_refine.h"

#include <ceres/ceres.h>

#include <cmath>
#include <vector>

#include "algorithms/localization/point_to_line_cost.h"

namespace toponav::algorithms {

MatchResult RefineWithCeres(const ScanMatcher& matcher, const Pose2d& start,
                            const CeresRefineOptions& options) {
  MatchResult out;
  out.pose = start;
  out.points = static_cast<int>(matcher.current_points());
  const ScanMatchParams& p = matcher.params();
  std::vector<LineCorrespondence> pairs(matcher.current_points());
  double pose[3] = {start.x_m, start.y_m, start.yaw_rad};
  for (int round = 0; round < options.rounds; ++round) {
    const double frac =
        options.rounds > 1 ? static_cast<double>(round) / (options.rounds - 1) : 1.0;
    const double radius = p.correspond_m + frac * (p.correspond_min_m - p.correspond_m);
    const size_t n = matcher.Correspondences({pose[0], pose[1], pose[2]}, radius, pairs);
    if (n < 6) return out;
    ceres::Problem problem;
    for (size_t i = 0; i < n; ++i) {
      const LineCorrespondence& c = pairs[i];
      problem.AddResidualBlock(PointToLineCost::Create(c.px, c.py, c.qx, c.qy, c.nx, c.ny),
                               new ceres::HuberLoss(p.huber_m), pose);
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = options.max_iterations_per_round;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    out.iterations += static_cast<int>(summary.iterations.size());
    if (round + 1 == options.rounds) {
      // Inliers, RMS and the covariance of the last problem.
      double sum_r2 = 0.0;
      int inliers = 0;
      for (size_t i = 0; i < n; ++i) {
        const LineCorrespondence& c = pairs[i];
        double r = 0.0;
        PointToLineCost(c.px, c.py, c.qx, c.qy, c.nx, c.ny)(pose, &r);
        sum_r2 += r * r;
        if (std::abs(r) < 3.0 * p.huber_m) ++inliers;
      }
      out.inliers = inliers;
      out.rms_m = std::sqrt(sum_r2 / static_cast<double>(n));
      ceres::Covariance::Options co;
      ceres::Covariance covariance(co);
      std::vector<std::pair<const double*, const double*>> blocks = {{pose, pose}};
      if (covariance.Compute(blocks, &problem)) {
        double cov[9];
        covariance.GetCovarianceBlock(pose, pose, cov);
        // Ceres' covariance is (J^T J)^-1 of the robustified problem; scale by the residual
        // variance so that it is in metres and radians squared.
        const double sigma2 =
            std::max(sum_r2 / std::max<double>(1.0, static_cast<double>(n) - 3.0), 1e-6);
        for (int r = 0; r < 3; ++r)
          for (int k = 0; k < 3; ++k) out.covariance(r, k) = sigma2 * cov[3 * r + k];
      }
    }
  }
  out.pose = {pose[0], pose[1], WrapAngle(pose[2])};
  out.ok = out.inliers >= std::max(10, static_cast<int>(0.3 * out.points));
  return out;
}

}  // namespace toponav::algorithms
