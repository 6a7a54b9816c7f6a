#include "algorithms/geometry/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m, double origin_x_m,
                             double origin_y_m)
    : width_(width),
      height_(height),
      resolution_m_(resolution_m),
      origin_x_m_(origin_x_m),
      origin_y_m_(origin_y_m),
      cells_(static_cast<size_t>(width) * static_cast<size_t>(height), 0) {}

namespace {

// floor(v) as a cell index. Far outside any grid (or NaN) it is clamped to +-2^30, still outside
// every grid: the cast of a larger value to int is undefined.
int CellIndex(double v) {
  constexpr double kFar = 1 << 30;
  const double c = std::floor(v);
  return c >= -kFar && c <= kFar ? static_cast<int>(c) : (c > 0 ? 1 << 30 : -(1 << 30));
}

}  // namespace

int OccupancyGrid::CellX(double x_m) const {
  return CellIndex((x_m - origin_x_m_) / resolution_m_);
}
int OccupancyGrid::CellY(double y_m) const {
  return CellIndex((y_m - origin_y_m_) / resolution_m_);
}

double OccupancyGrid::CastRay(double x_m, double y_m, double angle_rad, double max_range_m) const {
  const double dx = std::cos(angle_rad);
  const double dy = std::sin(angle_rad);
  int cx = CellX(x_m);
  int cy = CellY(y_m);
  if (Occupied(cx, cy)) return 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  const int step_x = dx > 0 ? 1 : -1;
  const int step_y = dy > 0 ? 1 : -1;
  const double gx = (x_m - origin_x_m_) / resolution_m_;
  const double gy = (y_m - origin_y_m_) / resolution_m_;
  // Distance (in cells) along the ray to the next vertical / horizontal cell boundary.
  double t_max_x =
      dx != 0 ? ((dx > 0 ? std::floor(gx) + 1 - gx : gx - std::floor(gx)) / std::abs(dx)) : inf;
  double t_max_y =
      dy != 0 ? ((dy > 0 ? std::floor(gy) + 1 - gy : gy - std::floor(gy)) / std::abs(dy)) : inf;
  const double t_delta_x = dx != 0 ? 1.0 / std::abs(dx) : inf;
  const double t_delta_y = dy != 0 ? 1.0 / std::abs(dy) : inf;
  const double max_cells = max_range_m / resolution_m_;
  while (true) {
    double t = 0.0;
    if (t_max_x < t_max_y) {
      t = t_max_x;
      t_max_x += t_delta_x;
      cx += step_x;
    } else {
      t = t_max_y;
      t_max_y += t_delta_y;
      cy += step_y;
    }
    if (t > max_cells) return max_range_m;
    if (Occupied(cx, cy)) return t * resolution_m_;
  }
}

bool OccupancyGrid::DiskOverlaps(double x_m, double y_m, double radius_m) const {
  const int x0 = CellX(x_m - radius_m), x1 = CellX(x_m + radius_m);
  const int y0 = CellY(y_m - radius_m), y1 = CellY(y_m + radius_m);
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      if (!Occupied(cx, cy)) continue;
      // Closest point of the cell to the disk centre.
      const double lx = origin_x_m_ + cx * resolution_m_;
      const double ly = origin_y_m_ + cy * resolution_m_;
      const double px = std::clamp(x_m, lx, lx + resolution_m_);
      const double py = std::clamp(y_m, ly, ly + resolution_m_);
      if (std::hypot(px - x_m, py - y_m) < radius_m) return true;
    }
  }
  return false;
}

void OccupancyGrid::FillDisk(double x_m, double y_m, double radius_m) {
  const int x0 = CellX(x_m - radius_m), x1 = CellX(x_m + radius_m);
  const int y0 = CellY(y_m - radius_m), y1 = CellY(y_m + radius_m);
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const double mx = origin_x_m_ + (cx + 0.5) * resolution_m_;
      const double my = origin_y_m_ + (cy + 0.5) * resolution_m_;
      if (std::hypot(mx - x_m, my - y_m) <= radius_m) Set(cx, cy, true);
    }
  }
}

void OccupancyGrid::FillPolygon(const std::vector<Pose2d>& v) {
  if (v.size() < 3) return;
  double x0 = v[0].x_m, x1 = x0, y0 = v[0].y_m, y1 = y0;
  for (const Pose2d& p : v) {
    x0 = std::min(x0, p.x_m);
    x1 = std::max(x1, p.x_m);
    y0 = std::min(y0, p.y_m);
    y1 = std::max(y1, p.y_m);
  }
  for (int cy = CellY(y0); cy <= CellY(y1); ++cy) {
    for (int cx = CellX(x0); cx <= CellX(x1); ++cx) {
      const double mx = origin_x_m_ + (cx + 0.5) * resolution_m_;
      const double my = origin_y_m_ + (cy + 0.5) * resolution_m_;
      bool inside = false;
      for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
        if ((v[i].y_m > my) != (v[j].y_m > my) &&
            mx < (v[j].x_m - v[i].x_m) * (my - v[i].y_m) / (v[j].y_m - v[i].y_m) + v[i].x_m) {
          inside = !inside;
        }
      }
      if (inside) Set(cx, cy, true);
    }
  }
}

}  // namespace toponav::algorithms
