// The bounding box of a point set given as coordinate arrays (the grids over point sets,
// localization/point_hash.h and localization/radius_cover.h, lay themselves out from it).
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>

namespace toponav::algorithms {

struct PointExtent {
  double min_x = 0.0, max_x = 0.0, min_y = 0.0, max_y = 0.0;
};

// The box of the first n points of (xs, ys); n >= 1 and at most both sizes.
inline PointExtent ExtentOf(std::span<const double> xs, std::span<const double> ys, size_t n) {
  PointExtent e{xs[0], xs[0], ys[0], ys[0]};
  for (size_t i = 0; i < n; ++i) {
    e.min_x = std::min(e.min_x, xs[i]);
    e.max_x = std::max(e.max_x, xs[i]);
    e.min_y = std::min(e.min_y, ys[i]);
    e.max_y = std::max(e.max_y, ys[i]);
  }
  return e;
}

}  // namespace toponav::algorithms
