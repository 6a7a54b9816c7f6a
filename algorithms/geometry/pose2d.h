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

// a (+) b: the pose b, given in the frame of a, in a's parent frame.
inline Pose2d Compose(const Pose2d& a, const Pose2d& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m,
          WrapAngle(a.yaw_rad + b.yaw_rad)};
}

// a^-1 (+) b: the pose b in the frame of a (both in one parent frame).
inline Pose2d Between(const Pose2d& a, const Pose2d& b) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(b.yaw_rad - a.yaw_rad)};
}

}  // namespace toponav::algorithms
