// The refinement's residual for Ceres: the distance along the reference line's normal n from the
// reference point q to the current point p moved by the pose (x, y, theta),
//     r = n . (R(theta) p + (x, y) - q),
// the same residual ScanMatcher::Refine minimises by hand (scan_matcher.h).
#pragma once

#include <ceres/ceres.h>

namespace toponav::algorithms {

struct PointToLineCost {
  PointToLineCost(double px, double py, double qx, double qy, double nx, double ny)
      : px_(px), py_(py), qx_(qx), qy_(qy), nx_(nx), ny_(ny) {}

  // pose = {x_m, y_m, theta_rad}
  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    using std::cos;
    using std::sin;
    const T c = cos(pose[2]), s = sin(pose[2]);
    const T x = pose[0] + c * px_ - s * py_;
    const T y = pose[1] + s * px_ + c * py_;
    residual[0] = nx_ * (x - qx_) + ny_ * (y - qy_);
    return true;
  }

  static ceres::CostFunction* Create(double px, double py, double qx, double qy, double nx,
                                     double ny) {
    return new ceres::AutoDiffCostFunction<PointToLineCost, 1, 3>(
        new PointToLineCost(px, py, qx, qy, nx, ny));
  }

 private:
  double px_, py_, qx_, qy_, nx_, ny_;
};

}  // namespace toponav::algorithms
