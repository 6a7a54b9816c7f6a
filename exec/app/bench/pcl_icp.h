// The scan-matching peer: PCL's IterativeClosestPoint (point-to-point, SVD), from Debian's
// libpcl-dev, kept in its own translation unit because its templates are heavy to compile.
#pragma once

#include <span>

#include "algorithms/geometry/pose2d.h"

namespace toponav::app::bench {

struct IcpResult {
  algorithms::Pose2d pose;  // the current scan's pose in the reference frame
  bool converged = false;
  double fitness = 0.0;  // PCL's mean squared correspondence distance
};

struct IcpOptions {
  double max_correspondence_m = 1.0;
  int max_iterations = 50;
  double transformation_epsilon = 1e-8;
  double fitness_epsilon = 1e-6;
};

IcpResult PclIcp(std::span<const double> ref_x, std::span<const double> ref_y,
                 std::span<const double> cur_x, std::span<const double> cur_y,
                 const algorithms::Pose2d& guess, const IcpOptions& options = {});

}  // namespace toponav::app::bench
