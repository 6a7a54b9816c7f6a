// An occupancy grid of what the lasers have seen, for the frontier explorer: each merged scan
// clears the cells along every ray up to its return (or to tau_max along bins with no return,
// from the scan's laser bubble) and marks the return's cell occupied. A cell is unknown until a
// ray touches it; occupied once a return hit it more often than rays passed through it.
// Sized at construction (side_m / cell_m cells a side, centred on `centre`); Integrate does not
// allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/exploration/laser_bubble.h"
#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

enum class CellState : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

class ScanGrid {
 public:
  ScanGrid(double side_m, double cell_m, double centre_x_m, double centre_y_m,
           const BubbleParams& bubble);
  void Integrate(const Pose2d& robot, std::span<const float> xs, std::span<const float> ys);

  int width() const { return width_; }
  double cell_m() const { return cell_m_; }
  bool InBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < width_; }
  int CellX(double x_m) const;
  int CellY(double y_m) const;
  double CentreX(int cx) const { return origin_x_m_ + (cx + 0.5) * cell_m_; }
  double CentreY(int cy) const { return origin_y_m_ + (cy + 0.5) * cell_m_; }
  CellState state(int cx, int cy) const {
    return state_[static_cast<size_t>(cy) * static_cast<size_t>(width_) + static_cast<size_t>(cx)];
  }
  CellState state(size_t index) const { return state_[index]; }
  size_t known_cells() const { return known_; }

 private:
  void Ray(double x0, double y0, double x1, double y1, bool hit);
  void Pass(int cx, int cy);

  double cell_m_;
  int width_;
  double origin_x_m_, origin_y_m_;
  std::vector<CellState> state_;
  std::vector<int16_t> evidence_;  // hits minus passes, clamped
  size_t known_ = 0;
  LaserBubble bubble_;
};

}  // namespace toponav::algorithms
