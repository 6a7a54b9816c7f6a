// A uniform grid over a fixed point set for nearest-neighbour queries within a radius (the
// "k-tree data structures" section 4.3 suggests, in their simplest form). Built into buffers
// sized at construction; Build and Nearest do not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace toponav::algorithms {

class PointHash {
 public:
  // Holds up to max_points points on a grid of at most max_cells_per_side^2 cells.
  PointHash(size_t max_points, int max_cells_per_side = 256);

  // Indexes the points with cells of at least `cell_m` (larger when the points span more than
  // max_cells_per_side cells). Points beyond max_points are ignored.
  void Build(std::span<const double> xs, std::span<const double> ys, double cell_m);
  // The nearest indexed point within `radius_m` of (x, y), or -1 (ties: the first in cell order).
  // Cells are searched in rings outwards from the query's, stopping once no farther ring can
  // hold a nearer point, so a radius of several cells costs little when a point is near.
  int Nearest(double x_m, double y_m, double radius_m, double* dist_m = nullptr) const;
  // Whether any indexed point lies within `radius_m` of (x, y): Nearest(...) >= 0, stopping at
  // the first one found.
  bool AnyWithin(double x_m, double y_m, double radius_m) const;
  size_t size() const { return n_; }
  double cell_m() const { return cell_m_; }

 private:
  size_t max_points_;
  int max_side_;
  size_t n_ = 0;
  double cell_m_ = 1.0;
  double x0_ = 0.0, y0_ = 0.0;
  int side_x_ = 0, side_y_ = 0;
  // The points sorted by cell (CSR), so that a cell's points are read in one run of memory:
  // cell_x_[k], cell_y_[k] is point order_[k].
  std::vector<double> cell_x_, cell_y_;
  std::vector<int32_t> start_;  // per cell, CSR offsets into order_
  std::vector<int32_t> order_;
  std::vector<int32_t> cell_of_;
  std::vector<int32_t> cursor_;
};

}  // namespace toponav::algorithms
