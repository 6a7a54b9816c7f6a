#include "algorithms/navigation/local_costmap.h"

#include <algorithm>
#include <cmath>

#include "algorithms/geometry/grid_traversal.h"

namespace toponav::algorithms {

LocalCostmap::LocalCostmap(const CostmapParams& params, double centre_x_m, double centre_y_m)
    : params_(params),
      n_(std::max(8, static_cast<int>(std::ceil(params.size_m / params.resolution_m)))),
      origin_x_m_(centre_x_m - 0.5 * n_ * params.resolution_m),
      origin_y_m_(centre_y_m - 0.5 * n_ * params.resolution_m),
      evidence_(static_cast<size_t>(n_) * n_, 0),
      shifted_(static_cast<size_t>(n_) * n_, 0),
      dist_m_(static_cast<size_t>(n_) * n_, static_cast<float>(params.max_distance_m)) {}

int LocalCostmap::CellX(double x_m) const {
  return static_cast<int>(std::floor((x_m - origin_x_m_) / params_.resolution_m));
}
int LocalCostmap::CellY(double y_m) const {
  return static_cast<int>(std::floor((y_m - origin_y_m_) / params_.resolution_m));
}

float LocalCostmap::DistanceAt(double x_m, double y_m) const {
  return Distance(CellX(x_m), CellY(y_m));
}

void LocalCostmap::Clear(double x0, double y0, double x1, double y1) {
  ForEachCellBefore(x0, y0, x1, y1, origin_x_m_, origin_y_m_, params_.resolution_m, 4 * n_,
                    [&](int cx, int cy) {
                      if (!InBounds(cx, cy)) return false;
                      uint8_t& e = evidence_[Index(cx, cy)];
                      if (e > 0) --e;
                      return true;
                    });
}

void LocalCostmap::AddScan(const Pose2d& robot, std::span<const float> xs,
                           std::span<const float> ys) {
  const double c = std::cos(robot.yaw_rad), s = std::sin(robot.yaw_rad);
  const size_t n = std::min(xs.size(), ys.size());
  for (size_t k = 0; k < n; ++k) {
    const double wx = robot.x_m + c * xs[k] - s * ys[k];
    const double wy = robot.y_m + s * xs[k] + c * ys[k];
    Clear(robot.x_m, robot.y_m, wx, wy);
    const int cx = CellX(wx), cy = CellY(wy);
    if (!InBounds(cx, cy)) continue;
    uint8_t& e = evidence_[Index(cx, cy)];
    e = static_cast<uint8_t>(std::min<int>(kMaxEvidence, e + kHit + 1));  // +1 undoes its clear
  }
  DistanceTransform();
}

void LocalCostmap::Recentre(double x_m, double y_m) {
  const int dx = static_cast<int>(std::lround((x_m - CentreX()) / params_.resolution_m));
  const int dy = static_cast<int>(std::lround((y_m - CentreY()) / params_.resolution_m));
  if (dx == 0 && dy == 0) return;
  std::fill(shifted_.begin(), shifted_.end(), 0);
  for (int y = 0; y < n_; ++y) {
    for (int x = 0; x < n_; ++x) {
      if (InBounds(x + dx, y + dy)) shifted_[Index(x, y)] = evidence_[Index(x + dx, y + dy)];
    }
  }
  evidence_.swap(shifted_);
  origin_x_m_ += dx * params_.resolution_m;
  origin_y_m_ += dy * params_.resolution_m;
  DistanceTransform();
}

void LocalCostmap::DistanceTransform() {
  const float cap = static_cast<float>(params_.max_distance_m);
  const float a = static_cast<float>(params_.resolution_m);
  const float d = a * static_cast<float>(M_SQRT2);
  for (size_t i = 0; i < dist_m_.size(); ++i) dist_m_[i] = evidence_[i] >= kOccupied ? 0.0f : cap;
  for (int y = 0; y < n_; ++y) {
    for (int x = 0; x < n_; ++x) {
      float& v = dist_m_[Index(x, y)];
      if (v == 0.0f) continue;
      if (x > 0) v = std::min(v, dist_m_[Index(x - 1, y)] + a);
      if (y > 0) {
        v = std::min(v, dist_m_[Index(x, y - 1)] + a);
        if (x > 0) v = std::min(v, dist_m_[Index(x - 1, y - 1)] + d);
        if (x + 1 < n_) v = std::min(v, dist_m_[Index(x + 1, y - 1)] + d);
      }
    }
  }
  for (int y = n_ - 1; y >= 0; --y) {
    for (int x = n_ - 1; x >= 0; --x) {
      float& v = dist_m_[Index(x, y)];
      if (v == 0.0f) continue;
      if (x + 1 < n_) v = std::min(v, dist_m_[Index(x + 1, y)] + a);
      if (y + 1 < n_) {
        v = std::min(v, dist_m_[Index(x, y + 1)] + a);
        if (x + 1 < n_) v = std::min(v, dist_m_[Index(x + 1, y + 1)] + d);
        if (x > 0) v = std::min(v, dist_m_[Index(x - 1, y + 1)] + d);
      }
    }
  }
}

}  // namespace toponav::algorithms
