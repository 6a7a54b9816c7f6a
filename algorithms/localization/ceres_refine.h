// The refinement of scan_matcher.h solved with Ceres: rounds of correspondences (radius shrinking
// from correspond_m to correspond_min_m), each a small problem over (x, y, theta) with one
// PointToLineCost per correspondence under a Huber loss, and the covariance of the final
// problem from ceres::Covariance. This allocates (Ceres does), so it serves benchmarks and
// offline processing; the real-time task uses ScanMatcher::Refine, which minimises the same
// cost without allocating.
#pragma once

#include "algorithms/localization/scan_matcher.h"

namespace toponav::algorithms {

struct CeresRefineOptions {
  int rounds = 5;
  int max_iterations_per_round = 10;
};

MatchResult RefineWithCeres(const ScanMatcher& matcher, const Pose2d& start,
                            const CeresRefineOptions& options = {});

}  // namespace toponav::algorithms
