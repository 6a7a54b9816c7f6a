#include "algorithms/localization/point_hash.h"

#include "algorithms/geometry/point_extent.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {

PointHash::PointHash(size_t max_points, int max_cells_per_side)
    : max_points_(max_points),
      max_side_(max_cells_per_side),
      cell_x_(max_points),
      cell_y_(max_points),
      start_(static_cast<size_t>(max_cells_per_side) * max_cells_per_side + 1),
      order_(max_points),
      cell_of_(max_points),
      cursor_(static_cast<size_t>(max_cells_per_side) * max_cells_per_side) {}

void PointHash::Build(std::span<const double> xs, std::span<const double> ys, double cell_m) {
  n_ = std::min({xs.size(), ys.size(), max_points_});
  if (n_ == 0) {
    side_x_ = side_y_ = 0;
    return;
  }
  const auto [min_x, max_x, min_y, max_y] = ExtentOf(xs, ys, n_);
  const double extent = std::max(max_x - min_x, max_y - min_y);
  cell_m_ = std::max(cell_m, extent / (max_side_ - 1));
  x0_ = min_x;
  y0_ = min_y;
  side_x_ = std::min(max_side_, static_cast<int>((max_x - min_x) / cell_m_) + 1);
  side_y_ = std::min(max_side_, static_cast<int>((max_y - min_y) / cell_m_) + 1);
  const size_t cells = static_cast<size_t>(side_x_) * side_y_;
  std::fill(start_.begin(), start_.begin() + static_cast<std::ptrdiff_t>(cells + 1), 0);
  for (size_t i = 0; i < n_; ++i) {
    const int cx = std::min(side_x_ - 1, static_cast<int>((xs[i] - x0_) / cell_m_));
    const int cy = std::min(side_y_ - 1, static_cast<int>((ys[i] - y0_) / cell_m_));
    cell_of_[i] = cy * side_x_ + cx;
    ++start_[cell_of_[i] + 1];
  }
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  // Counting sort of the points by cell (stable, so the result is deterministic).
  std::copy(start_.begin(), start_.begin() + static_cast<std::ptrdiff_t>(cells), cursor_.begin());
  for (size_t i = 0; i < n_; ++i) {
    const int32_t k = cursor_[cell_of_[i]]++;
    order_[k] = static_cast<int32_t>(i);
    cell_x_[k] = xs[i];
    cell_y_[k] = ys[i];
  }
}

int PointHash::Nearest(double x_m, double y_m, double radius_m, double* dist_m) const {
  if (n_ == 0) return -1;
  const int cx = static_cast<int>(std::floor((x_m - x0_) / cell_m_));
  const int cy = static_cast<int>(std::floor((y_m - y0_) / cell_m_));
  const int reach = std::max(1, static_cast<int>(std::ceil(radius_m / cell_m_)));
  double best2 = radius_m * radius_m;
  int best = -1;
  int32_t best_k = std::numeric_limits<int32_t>::max();
  // One cell's points; a tie goes to the point first in cell order (the lower k), as a scan of
  // the whole square in row order would pick it.
  auto visit = [&](int x, int y) {
    const int c = y * side_x_ + x;
    for (int32_t k = start_[c]; k < start_[c + 1]; ++k) {
      const double dx = cell_x_[k] - x_m, dy = cell_y_[k] - y_m;
      const double d2 = dx * dx + dy * dy;
      if (d2 < best2 || (d2 == best2 && best >= 0 && k < best_k)) {
        best2 = d2;
        best = order_[k];
        best_k = k;
      }
    }
  };
  const int y_lo = std::max(0, cy - reach), y_hi = std::min(side_y_ - 1, cy + reach);
  const int x_lo = std::max(0, cx - reach), x_hi = std::min(side_x_ - 1, cx + reach);
  // Ring r: the cells r steps (Chebyshev) from the query's. Once rings 0..r are searched, every
  // other point lies outside their square, so at least the query's distance to the square's
  // edge away (less a rounding margin): a best nearer than that ends the search.
  for (int r = 0; r <= reach; ++r) {
    for (int y = std::max(y_lo, cy - r); y <= std::min(y_hi, cy + r); ++y) {
      const bool edge_row = y == cy - r || y == cy + r;
      if (edge_row) {
        for (int x = std::max(x_lo, cx - r); x <= std::min(x_hi, cx + r); ++x) visit(x, y);
      } else {
        if (cx - r >= x_lo && cx - r <= x_hi) visit(cx - r, y);
        if (r > 0 && cx + r >= x_lo && cx + r <= x_hi) visit(cx + r, y);
      }
    }
    if (best < 0) continue;
    const double left = x0_ + (cx - r) * cell_m_, right = x0_ + (cx + r + 1) * cell_m_;
    const double bottom = y0_ + (cy - r) * cell_m_, top = y0_ + (cy + r + 1) * cell_m_;
    const double gap_m =
        std::min({x_m - left, right - x_m, y_m - bottom, top - y_m}) - 1e-9 * cell_m_;
    if (gap_m > 0.0 && best2 < gap_m * gap_m) break;
  }
  if (dist_m != nullptr && best >= 0) *dist_m = std::sqrt(best2);
  return best;
}

bool PointHash::AnyWithin(double x_m, double y_m, double radius_m) const {
  if (n_ == 0) return false;
  const int cx = static_cast<int>(std::floor((x_m - x0_) / cell_m_));
  const int cy = static_cast<int>(std::floor((y_m - y0_) / cell_m_));
  const int reach = std::max(1, static_cast<int>(std::ceil(radius_m / cell_m_)));
  const double r2 = radius_m * radius_m;
  // The query's own cell first, where a hit is likeliest; then the rest of the square.
  auto hit = [&](int x, int y) {
    const int c = y * side_x_ + x;
    for (int32_t k = start_[c]; k < start_[c + 1]; ++k) {
      const double dx = cell_x_[k] - x_m, dy = cell_y_[k] - y_m;
      if (dx * dx + dy * dy < r2) return true;
    }
    return false;
  };
  if (cx >= 0 && cx < side_x_ && cy >= 0 && cy < side_y_ && hit(cx, cy)) return true;
  for (int y = std::max(0, cy - reach); y <= std::min(side_y_ - 1, cy + reach); ++y) {
    for (int x = std::max(0, cx - reach); x <= std::min(side_x_ - 1, cx + reach); ++x) {
      if ((x != cx || y != cy) && hit(x, y)) return true;
    }
  }
  return false;
}

}  // namespace toponav::algorithms
