#include "algorithms/localization/radius_cover.h"

#include "algorithms/geometry/point_extent.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

RadiusCover::RadiusCover(int max_cells_per_side)
    : max_side_(max_cells_per_side),
      cells_(static_cast<size_t>(max_cells_per_side) * max_cells_per_side, Cell::kOutside) {}

void RadiusCover::Build(std::span<const double> xs, std::span<const double> ys, double radius_m) {
  const size_t n = std::min(xs.size(), ys.size());
  radius_m_ = radius_m;
  side_x_ = side_y_ = 0;
  if (n == 0 || radius_m <= 0.0) return;
  const auto [min_x, max_x, min_y, max_y] = ExtentOf(xs, ys, n);
  // The balls' bounding square, a cell wider on each side.
  const double extent = std::max(max_x - min_x, max_y - min_y) + 2.0 * radius_m;
  cell_m_ = std::max(0.25 * radius_m, extent / (max_side_ - 4));
  inv_cell_ = 1.0 / cell_m_;
  x0_ = min_x - radius_m - cell_m_;
  y0_ = min_y - radius_m - cell_m_;
  // Every ball inside the grid (a point beyond it is then beyond every ball): at most
  // extent / cell + 3 cells a side, which the cell size keeps within max_side_.
  side_x_ = static_cast<int>((max_x - x0_ + radius_m) / cell_m_) + 2;
  side_y_ = static_cast<int>((max_y - y0_ + radius_m) / cell_m_) + 2;
  if (side_x_ > max_side_ || side_y_ > max_side_) {
    side_x_ = side_y_ = 0;  // cannot happen; every query then goes to the exact test
    return;
  }
  std::fill_n(cells_.begin(), static_cast<size_t>(side_x_) * side_y_, Cell::kOutside);
  for (size_t i = 0; i < n; ++i) MarkBall(xs[i], ys[i]);
}

void RadiusCover::MarkBall(double px, double py) {
  // A margin of a millionth of the radius keeps both marks on the safe side of rounding.
  const double r2_in = radius_m_ * radius_m_ * (1.0 - 1e-6);
  const double r2_meet = radius_m_ * radius_m_ * (1.0 + 1e-6);
  const int x_lo = std::max(0, static_cast<int>(std::floor((px - radius_m_ - x0_) / cell_m_)) - 1);
  const int x_hi =
      std::min(side_x_ - 1, static_cast<int>(std::floor((px + radius_m_ - x0_) / cell_m_)) + 1);
  const int y_lo = std::max(0, static_cast<int>(std::floor((py - radius_m_ - y0_) / cell_m_)) - 1);
  const int y_hi =
      std::min(side_y_ - 1, static_cast<int>(std::floor((py + radius_m_ - y0_) / cell_m_)) + 1);
  for (int cy = y_lo; cy <= y_hi; ++cy) {
    const double bottom = y0_ + cy * cell_m_, top = bottom + cell_m_;
    const double near_y = std::clamp(py, bottom, top) - py;
    const double far_y = std::max(py - bottom, top - py);
    for (int cx = x_lo; cx <= x_hi; ++cx) {
      const double left = x0_ + cx * cell_m_, right = left + cell_m_;
      const double near_x = std::clamp(px, left, right) - px;
      const double far_x = std::max(px - left, right - px);
      Cell& c = cells_[static_cast<size_t>(cy) * side_x_ + cx];
      if (far_x * far_x + far_y * far_y < r2_in) {
        c = Cell::kInside;
      } else if (c == Cell::kOutside && near_x * near_x + near_y * near_y < r2_meet) {
        c = Cell::kEdge;
      }
    }
  }
}

}  // namespace toponav::algorithms
