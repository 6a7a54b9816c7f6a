// Whether a point lies within a radius of some point of a fixed set, in one lookup for most
// points: the heading search of section 4.3 (eq. 4.14, F.7) asks it of every current disk at
// every heading step, ten thousand times a match. A grid over the set's r-balls marks each cell
//   kInside   when one point's ball holds the whole cell: every query in it is within r;
//   kOutside  when no ball meets the cell: no query in it is;
//   kEdge     otherwise: the caller asks the exact test (PointHash::AnyWithin).
// The marks are conservative (a cell is kInside or kOutside only when that holds for its whole
// closed square, with a rounding margin), so the answers are exactly the exact test's. Buffers are
// sized at construction; Build and At do not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace toponav::algorithms {

class RadiusCover {
 public:
  enum class Cell : uint8_t { kOutside = 0, kEdge = 1, kInside = 2 };

  // A grid of at most max_cells_per_side^2 cells.
  explicit RadiusCover(int max_cells_per_side = 512);

  // Marks the cells for the balls of radius_m about (xs[i], ys[i]); cells are a quarter of the
  // radius, or larger when the set spans more than max_cells_per_side of them.
  void Build(std::span<const double> xs, std::span<const double> ys, double radius_m);
  // Inline: the heading search calls it ten thousand times a match.
  Cell At(double x_m, double y_m) const {
    if (side_x_ == 0) return Cell::kEdge;  // no grid: ask the exact test
    const double fx = (x_m - x0_) * inv_cell_, fy = (y_m - y0_) * inv_cell_;
    // A point beyond the grid is beyond every ball (NaN too: then no ball holds it).
    if (!(fx >= 0.0 && fy >= 0.0 && fx < side_x_ && fy < side_y_)) return Cell::kOutside;
    return cells_[static_cast<size_t>(fy) * side_x_ + static_cast<size_t>(fx)];
  }
  // The radius of the last Build (negative before the first).
  double radius_m() const { return radius_m_; }

 private:
  // Marks one ball's cells: kInside where its farthest corner is within the radius, at least
  // kEdge where its nearest point is.
  void MarkBall(double px, double py);

  int max_side_;
  double radius_m_ = -1.0;
  double cell_m_ = 1.0, inv_cell_ = 1.0;
  double x0_ = 0.0, y0_ = 0.0;
  int side_x_ = 0, side_y_ = 0;
  std::vector<Cell> cells_;
};

}  // namespace toponav::algorithms
