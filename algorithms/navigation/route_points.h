// A route (the guide's, route_grid.h) held in a buffer sized at construction, with the two
// queries its users share: the point nearest the robot, and the length left from there. Used by
// both controllers and by nav's progress check; Set and the queries do not allocate.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

class RoutePoints {
 public:
  explicit RoutePoints(size_t capacity) : points_(std::max<size_t>(1, capacity)) {}

  // Keeps the first `capacity` points of `route`.
  void Set(std::span<const Pose2d> route) {
    len_ = std::min(route.size(), points_.size());
    std::copy_n(route.begin(), len_, points_.begin());
  }
  // Keeps point(i) for i < n (at most `capacity`), for routes held in another form.
  template <typename PointAt>
  void Assign(size_t n, PointAt&& point) {
    len_ = std::min(n, points_.size());
    for (size_t i = 0; i < len_; ++i) points_[i] = point(i);
  }
  void Clear() { len_ = 0; }
  bool empty() const { return len_ == 0; }
  size_t size() const { return len_; }
  const Pose2d& operator[](size_t i) const { return points_[i]; }
  std::span<const Pose2d> view() const { return {points_.data(), len_}; }

  // The index of the point nearest (x, y), the first of equals; 0 when empty.
  size_t Nearest(double x_m, double y_m) const {
    size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < len_; ++k) {
      const double d = std::hypot(points_[k].x_m - x_m, points_[k].y_m - y_m);
      if (d < best) best = d, nearest = k;
    }
    return nearest;
  }
  // From (x, y) to the nearest point, then along the route to its end.
  double Remaining(double x_m, double y_m) const {
    const size_t k0 = Nearest(x_m, y_m);
    double along = std::hypot(points_[k0].x_m - x_m, points_[k0].y_m - y_m);
    for (size_t k = k0; k + 1 < len_; ++k) {
      along += std::hypot(points_[k + 1].x_m - points_[k].x_m, points_[k + 1].y_m - points_[k].y_m);
    }
    return along;
  }

 private:
  std::vector<Pose2d> points_;
  size_t len_ = 0;
};

}  // namespace toponav::algorithms
