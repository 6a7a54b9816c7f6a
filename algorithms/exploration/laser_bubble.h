// The laser bubble surface B_l(x_k, t) of thesis eq. 3.1 (appendix B): the depth of the merged
// 360 degree scan over pan bins around the robot. The errata's reading of appendix B: the bubble
// is over (pan, tilt) and a 2D laser gives the tilt = 0 ring, so this is one ring of `bins` pan
// directions in the robot frame (bin i covers [i, i+1) * 2 pi / bins).
//
// Every bin starts at the sensor's maximum range tau_max (rho_0 = 0 here, so "rho_0 + tau_max"
// and "tau_max" of eqs. 3.4 and 3.11 are one condition, as the errata says) and each return
// deforms it: the bin keeps its nearest return. A bin that stays at tau_max is an open viewing
// direction (eq. 3.4).
//
// Also here: the visibility v(c; x) of eq. 3.7 and the optimistic transform of section 3.5.2
// (eq. 3.10): the bubble a hypothetical base point x' would see, every bin at tau_max and then
// deformed by this bubble's returns moved into x' (the minimum where several land in one bin).
#pragma once

#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct BubbleParams {
  int bins = 360;
  double max_range_m = 5.6;    // tau_max: the URG-04LX's
  double open_margin_m = 0.1;  // a bin this close to tau_max counts as open
};

// The config keys of BubbleParams (algorithms/param_table.h).
inline ParamRows<BubbleParams> BubbleParamRows() {
  static const ParamRow<BubbleParams> kRows[] = {
      {"explore.bins", &BubbleParams::bins, 36, 3600, "", "the laser bubble's pan bins"},
  };
  return kRows;
}

class LaserBubble {
 public:
  explicit LaserBubble(const BubbleParams& params = {});

  // All bins back to tau_max.
  void Reset();
  // Deforms the bin of a return at (x_m, y_m) in the robot frame.
  void AddPoint(double x_m, double y_m);
  // Reset, then every return (robot frame).
  void Build(std::span<const float> xs, std::span<const float> ys);
  void Build(std::span<const double> xs, std::span<const double> ys);

  int bins() const { return static_cast<int>(range_m_.size()); }
  double max_range_m() const { return params_.max_range_m; }
  double range_m(int bin) const { return range_m_[static_cast<size_t>(Wrap(bin))]; }
  bool open(int bin) const { return range_m(bin) >= params_.max_range_m - params_.open_margin_m; }
  // The bin's centre direction in the robot frame, in (-pi, pi].
  double BinBearing(int bin) const;
  int BinOf(double bearing_rad) const;
  double RangeAlong(double bearing_rad) const { return range_m(BinOf(bearing_rad)); }
  int Wrap(int bin) const {
    const int n = bins();
    return ((bin % n) + n) % n;
  }
  // The optimistic bubble at `to` (eq. 3.10) from this bubble taken at `from` (both in one
  // frame), written into *out (which must have the same number of bins).
  void TransformOptimistic(const Pose2d& from, const Pose2d& to, LaserBubble* out) const;

 private:
  BubbleParams params_;
  std::vector<double> range_m_;
};

// v(c; x_k) of eq. 3.7: the location (cx_m, cy_m) is visible from base point `base` (whose
// bubble is `bubble`) when the depth towards it is greater than its distance.
bool Visible(const LaserBubble& bubble, const Pose2d& base, double cx_m, double cy_m);

}  // namespace toponav::algorithms
