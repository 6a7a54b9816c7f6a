// A test fixture: a noise-free 360-degree laser scan (720 beams to 5.6 m, base_link) of circles
// in the world, for the navigation tests.
#pragma once

#include <cmath>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::testing {

// A 360-degree scan (base_link) of circles in the world, from `robot`.
struct Circle {
  double x, y, r;
};
inline void ScanCircles(const algorithms::Pose2d& robot, const std::vector<Circle>& circles,
                        std::vector<float>* xs, std::vector<float>* ys) {
  xs->clear();
  ys->clear();
  for (int i = 0; i < 720; ++i) {
    const double a = robot.yaw_rad + i * M_PI / 360.0;
    const double ux = std::cos(a), uy = std::sin(a);
    double best = 5.6;
    for (const Circle& c : circles) {
      const double ox = robot.x_m - c.x, oy = robot.y_m - c.y;
      const double b = ox * ux + oy * uy;
      const double disc = b * b - (ox * ox + oy * oy - c.r * c.r);
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0.02 && t < best) best = t;
    }
    if (best >= 5.6) continue;
    const double lx = best * std::cos(i * M_PI / 360.0), ly = best * std::sin(i * M_PI / 360.0);
    xs->push_back(static_cast<float>(lx));
    ys->push_back(static_cast<float>(ly));
  }
}

}  // namespace toponav::testing
