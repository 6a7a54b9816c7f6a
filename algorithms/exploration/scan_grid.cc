#include "algorithms/exploration/scan_grid.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

ScanGrid::ScanGrid(double side_m, double cell_m, double centre_x_m, double centre_y_m,
                   const BubbleParams& bubble)
    : cell_m_(cell_m),
      width_(std::max(4, static_cast<int>(std::ceil(side_m / cell_m)))),
      origin_x_m_(centre_x_m - 0.5 * width_ * cell_m),
      origin_y_m_(centre_y_m - 0.5 * width_ * cell_m),
      state_(static_cast<size_t>(width_) * static_cast<size_t>(width_), CellState::kUnknown),
      evidence_(state_.size(), 0),
      bubble_(bubble) {}

int ScanGrid::CellX(double x_m) const {
  return static_cast<int>(std::floor((x_m - origin_x_m_) / cell_m_));
}
int ScanGrid::CellY(double y_m) const {
  return static_cast<int>(std::floor((y_m - origin_y_m_) / cell_m_));
}

void ScanGrid::Pass(int cx, int cy) {
  if (!InBounds(cx, cy)) return;
  const size_t i = static_cast<size_t>(cy) * static_cast<size_t>(width_) + static_cast<size_t>(cx);
  if (state_[i] == CellState::kUnknown) ++known_;
  evidence_[i] = static_cast<int16_t>(std::max(-50, evidence_[i] - 1));
  state_[i] = evidence_[i] > 0 ? CellState::kOccupied : CellState::kFree;
}

void ScanGrid::Ray(double x0, double y0, double x1, double y1, bool hit) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int steps = static_cast<int>(len / (0.5 * cell_m_));
  int last_x = CellX(x0) - 1000, last_y = 0;
  const int hx = CellX(x1), hy = CellY(y1);
  for (int s = 0; s <= steps; ++s) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(s) / steps;
    const int cx = CellX(x0 + t * (x1 - x0)), cy = CellY(y0 + t * (y1 - y0));
    if (cx == last_x && cy == last_y) continue;
    last_x = cx;
    last_y = cy;
    if (hit && cx == hx && cy == hy) break;
    Pass(cx, cy);
  }
  if (!hit || !InBounds(hx, hy)) return;
  const size_t i = static_cast<size_t>(hy) * static_cast<size_t>(width_) + static_cast<size_t>(hx);
  if (state_[i] == CellState::kUnknown) ++known_;
  evidence_[i] = static_cast<int16_t>(std::min(50, evidence_[i] + 3));
  state_[i] = evidence_[i] > 0 ? CellState::kOccupied : CellState::kFree;
}

void ScanGrid::Integrate(const Pose2d& robot, std::span<const float> xs,
                         std::span<const float> ys) {
  const double c = std::cos(robot.yaw_rad), s = std::sin(robot.yaw_rad);
  const size_t n = std::min(xs.size(), ys.size());
  for (size_t i = 0; i < n; ++i) {
    const double px = robot.x_m + c * xs[i] - s * ys[i];
    const double py = robot.y_m + s * xs[i] + c * ys[i];
    Ray(robot.x_m, robot.y_m, px, py, true);
  }
  // Directions with no return are free to the sensor's range.
  bubble_.Build(xs, ys);
  for (int b = 0; b < bubble_.bins(); ++b) {
    if (!bubble_.open(b)) continue;
    const double a = robot.yaw_rad + bubble_.BinBearing(b);
    const double r = bubble_.max_range_m() - 0.5 * cell_m_;
    Ray(robot.x_m, robot.y_m, robot.x_m + r * std::cos(a), robot.y_m + r * std::sin(a), false);
  }
}

}  // namespace toponav::algorithms
