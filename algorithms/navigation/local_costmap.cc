#include "algorithms/navigation/local_costmap.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

LocalCostmap::LocalCostmap(const CostmapParams& params, double centre_x_m, double centre_y_m)
    : params_(params),
      n_(std::max(8, static_cast<int>(std::ceil(params.size_m / params.resolution_m)))),
      origin_x_m_(centre_x_m - 0.5 * n_ * params.resolution_m),
      origin_y_m_(centre_y_m - 0.5 * n_ * params.resolution_m),
      evidence_(static_cast<size_t>(n_) * n_, 0),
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
  // Amanatides-Woo traversal from (x0, y0) to the cell before (x1, y1).
  const double res = params_.resolution_m;
  int cx = CellX(x0), cy = CellY(y0);
  const int ex = CellX(x1), ey = CellY(y1);
  const double dx = x1 - x0, dy = y1 - y0;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inv_dx = dx != 0.0 ? std::abs(1.0 / dx) : 1e30;
  const double inv_dy = dy != 0.0 ? std::abs(1.0 / dy) : 1e30;
  const double bx = origin_x_m_ + (cx + (sx > 0 ? 1 : 0)) * res;
  const double by = origin_y_m_ + (cy + (sy > 0 ? 1 : 0)) * res;
  double tx = dx != 0.0 ? (bx - x0) * (1.0 / dx) : 1e30;
  double ty = dy != 0.0 ? (by - y0) * (1.0 / dy) : 1e30;
  const double step_tx = res * inv_dx, step_ty = res * inv_dy;
  for (int guard = 0; guard < 4 * n_; ++guard) {
    if (cx == ex && cy == ey) return;
    if (!InBounds(cx, cy)) return;
    uint8_t& e = evidence_[Index(cx, cy)];
    if (e > 0) --e;
    if (tx < ty) {
      tx += step_tx;
      cx += sx;
    } else {
      ty += step_ty;
      cy += sy;
    }
  }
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
