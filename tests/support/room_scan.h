// A test fixture: the 360-degree laser scan of an L-shaped room with a pillar, exact (no noise),
// for the scan matcher's and the laser_loc task's tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::testing {

// The range along the unit ray (ux, uy) from (x, y) to the nearest of the wall segments
// {x0, y0, x1, y1}, or max_range_m when none is nearer.
inline double NearestWallHit(double x, double y, double ux, double uy,
                             const std::vector<std::array<double, 4>>& walls, double max_range_m) {
  double best = max_range_m;
  for (const auto& w : walls) {
    const double ex = w[2] - w[0], ey = w[3] - w[1];
    const double den = ux * ey - uy * ex;
    if (std::abs(den) < 1e-12) continue;
    const double t = ((w[0] - x) * ey - (w[1] - y) * ex) / den;
    const double s = ((w[0] - x) * uy - (w[1] - y) * ux) / den;
    if (t > 0.02 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
  }
  return best;
}

// A 360-degree scan of an L-shaped room with a pillar, from `pose` (world), in the robot frame.
inline void RoomScan(const algorithms::Pose2d& pose, std::vector<double>* xs,
                     std::vector<double>* ys) {
  xs->clear();
  ys->clear();
  const std::vector<std::array<double, 4>> walls = {
      {-2, -2, 6, -2}, {6, -2, 6, 1}, {6, 1, 2, 1}, {2, 1, 2, 4}, {2, 4, -2, 4}, {-2, 4, -2, -2}};
  for (int i = 0; i < 720; ++i) {
    const double a = pose.yaw_rad + i * M_PI / 360.0;
    const double ux = std::cos(a), uy = std::sin(a);
    double best = NearestWallHit(pose.x_m, pose.y_m, ux, uy, walls, 30.0);
    // A pillar of radius 0.2 at (4, -1).
    const double ox = pose.x_m - 4.0, oy = pose.y_m + 1.0;
    const double b = ox * ux + oy * uy, disc = b * b - (ox * ox + oy * oy - 0.04);
    if (disc >= 0.0 && -b - std::sqrt(disc) > 0.02) best = std::min(best, -b - std::sqrt(disc));
    if (best >= 30.0) continue;
    const double la = i * M_PI / 360.0;
    xs->push_back(best * std::cos(la));
    ys->push_back(best * std::sin(la));
  }
}

// A 360-degree scan (0.5 degree steps) of wall segments {x0, y0, x1, y1} from `pose` (world), in
// the robot frame, up to max_range_m. `ripple_m` adds a deterministic range error (a few
// millimetres, as a real laser's), which tilts the fitted normals as real noise does.
inline void SegmentScan(const algorithms::Pose2d& pose,
                        const std::vector<std::array<double, 4>>& walls, double max_range_m,
                        double ripple_m, std::vector<double>* xs, std::vector<double>* ys) {
  xs->clear();
  ys->clear();
  for (int i = 0; i < 720; ++i) {
    const double a = pose.yaw_rad + i * M_PI / 360.0;
    const double ux = std::cos(a), uy = std::sin(a);
    double best = NearestWallHit(pose.x_m, pose.y_m, ux, uy, walls, max_range_m);
    if (best >= max_range_m) continue;
    best += ripple_m * std::sin(17.0 * i) * std::cos(5.0 * i);
    const double la = i * M_PI / 360.0;
    xs->push_back(best * std::cos(la));
    ys->push_back(best * std::sin(la));
  }
}

}  // namespace toponav::testing
