// The cells a segment crosses on a square grid (Amanatides and Woo, "A fast voxel traversal
// algorithm", 1987): each step moves to the neighbour whose boundary the segment meets first.
#pragma once

#include <cmath>

namespace toponav::algorithms {

// Calls visit(cx, cy) for each cell from the one holding (x0, y0) up to, not including, the one
// holding (x1, y1), on the grid whose cell (0, 0) has its corner at (origin_x_m, origin_y_m).
// Stops early when visit returns false, or after max_cells cells.
template <typename Visit>
void ForEachCellBefore(double x0, double y0, double x1, double y1, double origin_x_m,
                       double origin_y_m, double cell_m, int max_cells, Visit&& visit) {
  int cx = static_cast<int>(std::floor((x0 - origin_x_m) / cell_m));
  int cy = static_cast<int>(std::floor((y0 - origin_y_m) / cell_m));
  const int ex = static_cast<int>(std::floor((x1 - origin_x_m) / cell_m));
  const int ey = static_cast<int>(std::floor((y1 - origin_y_m) / cell_m));
  const double dx = x1 - x0, dy = y1 - y0;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double inv_dx = dx != 0.0 ? std::abs(1.0 / dx) : 1e30;
  const double inv_dy = dy != 0.0 ? std::abs(1.0 / dy) : 1e30;
  const double bx = origin_x_m + (cx + (sx > 0 ? 1 : 0)) * cell_m;
  const double by = origin_y_m + (cy + (sy > 0 ? 1 : 0)) * cell_m;
  double tx = dx != 0.0 ? (bx - x0) * (1.0 / dx) : 1e30;
  double ty = dy != 0.0 ? (by - y0) * (1.0 / dy) : 1e30;
  const double step_tx = cell_m * inv_dx, step_ty = cell_m * inv_dy;
  for (int guard = 0; guard < max_cells; ++guard) {
    if (cx == ex && cy == ey) return;
    if (!visit(cx, cy)) return;
    if (tx < ty) {
      tx += step_tx;
      cx += sx;
    } else {
      ty += step_ty;
      cy += sy;
    }
  }
}

}  // namespace toponav::algorithms
