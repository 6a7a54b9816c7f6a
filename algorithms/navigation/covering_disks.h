// Obstacles as covering disks (thesis section 2.4) and the polar range table used for the
// visibility test of eq. 2.7.
//
// Segmentation (eq. 2.10): consecutive readings i, i+1 (ranges q_i, q_{i+1} from the robot
// centre) belong to one segment while |q_i - q_{i+1}| / (q_i + q_{i+1}) <= tau_d. A segment also
// ends where the two lasers' scans meet and where consecutive points are further apart than
// 2 rho_max (dropped readings in between).
//
// Covering (eqs. 2.11-2.12, errata reading): each segment is covered greedily from its first
// point. A disk grows over the following points while their bounding box's half diagonal stays
// <= rho_max; its centre is the box's centre and its radius the largest distance from the centre
// to one of its points (at least min_radius_m). So every laser point lies in some disk, no disk is
// larger than rho_max, and a segment shorter than 2 rho_max (its box fits) gets one disk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct Disk {
  double x_m = 0.0;
  double y_m = 0.0;
  double r_m = 0.0;
  int64_t stamp_ns = 0;  // when it was seen
};

struct CoveringParams {
  double tau_d = 0.05;          // relative range jump that splits segments (eq. 2.10)
  double rho_max_m = 0.2;       // largest disk radius
  double min_radius_m = 0.025;  // radius of a one-point disk
};

// The config keys of CoveringParams (algorithms/param_table.h).
inline ParamRows<CoveringParams> CoveringParamRows() {
  static const ParamRow<CoveringParams> kRows[] = {
      {"nav.tau_d", &CoveringParams::tau_d, 0.001, 1.0, "",
       "a segment splits at this relative range jump (eq. 2.10)"},
      {"nav.rho_max_m", &CoveringParams::rho_max_m, 0.02, 2.0, "m", "the largest covering disk"},
  };
  return kRows;
}

// Covers the points (xs, ys), in scan order with segment breaks at `breaks` (indices where a new
// laser's scan starts), with disks; writes at most out.size() disks and returns how many.
size_t CoverWithDisks(std::span<const float> xs, std::span<const float> ys,
                      std::span<const size_t> breaks, const CoveringParams& params,
                      int64_t stamp_ns, std::span<Disk> out);

// The merged scan as ranges over bearing bins around the robot: the nearest return per bin, or
// +infinity where no reading fell (beyond range or unseen). Built from points in base_link.
class PolarScan {
 public:
  static constexpr int kBins = 720;  // 0.5 degree bins
  void Build(std::span<const float> xs, std::span<const float> ys);
  // The nearest return in the bins within +-half_width_rad of `bearing_rad`.
  double RangeAt(double bearing_rad, double half_width_rad = 0.0) const;
  // Eq. 2.7: p (base_link) is visible when the scan's reading in its direction is beyond |p|.
  // The check spans the bins the robot's body (radius body_m) would sweep at that distance.
  bool Visible(double x_m, double y_m, double body_m) const;
  bool empty() const { return points_ == 0; }

 private:
  static int Bin(double bearing_rad);
  float range_m_[kBins] = {};
  size_t points_ = 0;
};

}  // namespace toponav::algorithms
