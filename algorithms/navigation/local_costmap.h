// The baseline's occupancy grid (thesis section 2.5: "A* on an occupancy grid built from the
// lasers"), a window of the odom frame centred on where the robot started; Recentre moves it
// (whole cells, what it still covers is kept), so that it can follow the robot through a building.
//
// Each scan: cells along each beam lose one unit of evidence (ray clearing, Amanatides-Woo
// traversal) and the beam's end cell gains kHit; a cell is occupied at >= kOccupied. After
// marking, a chamfer distance transform (8-neighbour, weights 1 and sqrt 2, in metres, capped at
// max_distance_m) gives each cell's distance to the nearest occupied cell, which is what A* and
// DWA use for collision (distance < robot radius) and cost. Everything is sized at construction.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct CostmapParams {
  // Square window side. It follows the robot as a local costmap does under a global route (the
  // guide's); 24 m made A* flood four times the cells on building floors when the target was
  // blocked (docs/benchmarks/navigation.md, "Real buildings").
  double size_m = 12.0;
  double resolution_m = 0.05;
  double max_distance_m = 1.0;  // distance transform cap
};

// The config keys of CostmapParams (algorithms/param_table.h).
inline ParamRows<CostmapParams> CostmapParamRows() {
  static const ParamRow<CostmapParams> kRows[] = {
      {"nav.costmap_size_m", &CostmapParams::size_m, 2.0, 100.0, "m",
       "the side of A* + DWA's costmap window"},
  };
  return kRows;
}

class LocalCostmap {
 public:
  static constexpr uint8_t kHit = 4;
  static constexpr uint8_t kOccupied = 4;
  static constexpr uint8_t kMaxEvidence = 12;

  // Centred on `centre` (odom frame).
  LocalCostmap(const CostmapParams& params, double centre_x_m, double centre_y_m);

  // Marks a scan (base_link points, `robot` in odom) and refreshes the distance transform.
  void AddScan(const Pose2d& robot, std::span<const float> xs, std::span<const float> ys);
  // Moves the window's centre to the cell boundary nearest (x, y); cells that come into the
  // window are unknown (free).
  void Recentre(double x_m, double y_m);
  double CentreX() const { return origin_x_m_ + 0.5 * n_ * params_.resolution_m; }
  double CentreY() const { return origin_y_m_ + 0.5 * n_ * params_.resolution_m; }

  int size() const { return n_; }
  double resolution_m() const { return params_.resolution_m; }
  bool InBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < n_ && cy < n_; }
  int CellX(double x_m) const;
  int CellY(double y_m) const;
  double CellCentreX(int cx) const { return origin_x_m_ + (cx + 0.5) * params_.resolution_m; }
  double CellCentreY(int cy) const { return origin_y_m_ + (cy + 0.5) * params_.resolution_m; }
  bool Occupied(int cx, int cy) const {
    return InBounds(cx, cy) && evidence_[Index(cx, cy)] >= kOccupied;
  }
  // Distance (m) to the nearest occupied cell; 0 outside the window.
  float DistanceAt(double x_m, double y_m) const;
  float Distance(int cx, int cy) const { return InBounds(cx, cy) ? dist_m_[Index(cx, cy)] : 0.0f; }
  size_t Index(int cx, int cy) const { return static_cast<size_t>(cy) * n_ + cx; }

 private:
  void Clear(double x0, double y0, double x1, double y1);
  void DistanceTransform();

  CostmapParams params_;
  int n_;
  double origin_x_m_, origin_y_m_;
  std::vector<uint8_t> evidence_;
  std::vector<uint8_t> shifted_;  // Recentre's scratch
  std::vector<float> dist_m_;
};

}  // namespace toponav::algorithms
