// A planar pose (REP-103: x forward, y left, yaw counter-clockwise) and angle helpers.
#pragma once

#include <cmath>

namespace toponav::algorithms {

struct Pose2d {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a_rad) {
  double r = std::remainder(a_rad, 2.0 * M_PI);
  if (r <= -M_PI) r += 2.0 * M_PI;
  return r;
}

}  // namespace toponav::algorithms
