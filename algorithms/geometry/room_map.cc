#include "algorithms/geometry/room_map.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace toponav::algorithms {

bool PolygonContains(const RoomPolygon& room, double x, double y) {
  const auto& v = room.vertices_m;
  bool in = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const auto [xi, yi] = v[i];
    const auto [xj, yj] = v[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

RoomMap::RoomMap(std::vector<RoomPolygon> rooms, double cell_m)
    : rooms_(std::move(rooms)), cell_m_(cell_m) {
  double x_lo = 1e300, y_lo = 1e300, x_hi = -1e300, y_hi = -1e300;
  for (const RoomPolygon& r : rooms_) {
    for (const auto& [x, y] : r.vertices_m) {
      x_lo = std::min(x_lo, x);
      y_lo = std::min(y_lo, y);
      x_hi = std::max(x_hi, x);
      y_hi = std::max(y_hi, y);
    }
  }
  if (rooms_.empty() || !(x_hi > x_lo) || !(y_hi > y_lo)) return;
  x0_ = x_lo;
  y0_ = y_lo;
  width_ = static_cast<int>(std::ceil((x_hi - x_lo) / cell_m_)) + 1;
  height_ = static_cast<int>(std::ceil((y_hi - y_lo) / cell_m_)) + 1;
  cells_.assign(static_cast<size_t>(width_) * static_cast<size_t>(height_), -1);
  std::map<std::pair<int32_t, int32_t>, int64_t> shared;
  for (size_t r = 0; r < rooms_.size(); ++r) {
    const RoomPolygon& room = rooms_[r];
    if (room.vertices_m.size() < 3) continue;
    double rx_lo = 1e300, ry_lo = 1e300, rx_hi = -1e300, ry_hi = -1e300;
    for (const auto& [x, y] : room.vertices_m) {
      rx_lo = std::min(rx_lo, x);
      ry_lo = std::min(ry_lo, y);
      rx_hi = std::max(rx_hi, x);
      ry_hi = std::max(ry_hi, y);
    }
    const int c0 = static_cast<int>((rx_lo - x0_) / cell_m_),
              c1 = static_cast<int>((rx_hi - x0_) / cell_m_);
    const int r0 = static_cast<int>((ry_lo - y0_) / cell_m_),
              r1 = static_cast<int>((ry_hi - y0_) / cell_m_);
    for (int row = std::max(0, r0); row <= std::min(height_ - 1, r1); ++row) {
      for (int col = std::max(0, c0); col <= std::min(width_ - 1, c1); ++col) {
        const double x = x0_ + (col + 0.5) * cell_m_, y = y0_ + (row + 0.5) * cell_m_;
        if (!PolygonContains(room, x, y)) continue;
        int16_t& cell = cells_[static_cast<size_t>(row) * static_cast<size_t>(width_) +
                               static_cast<size_t>(col)];
        if (cell >= 0) {
          ++shared[{cell, static_cast<int32_t>(r)}];
        } else {
          cell = static_cast<int16_t>(r);
        }
      }
    }
  }
  for (const auto& [pair, count] : shared) {
    const double area = static_cast<double>(count) * cell_m_ * cell_m_;
    overlaps_.push_back({area, pair.first, pair.second});
  }
}

int32_t RoomMap::RoomAt(double x, double y) const {
  if (cells_.empty()) return -1;
  const int col = static_cast<int>(std::floor((x - x0_) / cell_m_));
  const int row = static_cast<int>(std::floor((y - y0_) / cell_m_));
  if (col < 0 || row < 0 || col >= width_ || row >= height_) return -1;
  return cells_[static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col)];
}

}  // namespace toponav::algorithms
