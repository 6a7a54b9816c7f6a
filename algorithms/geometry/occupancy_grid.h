// A 2D occupancy grid (ROS map_server convention: cell (0, 0) is the bottom-left, at `origin`),
// with the two queries the simulator needs: a ray cast and a disk overlap test.
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, double resolution_m, double origin_x_m, double origin_y_m);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  double origin_x_m() const { return origin_x_m_; }
  double origin_y_m() const { return origin_y_m_; }
  bool empty() const { return cells_.empty(); }

  bool InBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  // Outside the grid counts as occupied (the world is closed).
  bool Occupied(int cx, int cy) const {
    return !InBounds(cx, cy) || cells_[static_cast<size_t>(cy) * width_ + cx] != 0;
  }
  void Set(int cx, int cy, bool occupied) {
    if (InBounds(cx, cy)) cells_[static_cast<size_t>(cy) * width_ + cx] = occupied ? 1 : 0;
  }
  int CellX(double x_m) const;
  int CellY(double y_m) const;
  bool OccupiedAt(double x_m, double y_m) const { return Occupied(CellX(x_m), CellY(y_m)); }

  // Distance from (x, y) along `angle` to the first occupied cell (grid traversal of Amanatides
  // and Woo), or max_range_m when none is hit.
  double CastRay(double x_m, double y_m, double angle_rad, double max_range_m) const;
  // True when a disk of radius r at (x, y) overlaps an occupied cell.
  bool DiskOverlaps(double x_m, double y_m, double radius_m) const;
  // Marks every cell whose centre is within r of (x, y).
  void FillDisk(double x_m, double y_m, double radius_m);
  // Marks every cell whose centre is inside the polygon (even-odd rule).
  void FillPolygon(const std::vector<Pose2d>& vertices);

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.05;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  std::vector<uint8_t> cells_;
};

}  // namespace toponav::algorithms
