#include "algorithms/exploration/view_directions.h"

#include <cmath>

namespace toponav::algorithms {
namespace {

bool Push(const ViewDirection& v, std::vector<ViewDirection>* out) {
  if (out->size() >= out->capacity()) return false;
  out->push_back(v);
  return true;
}

}  // namespace

size_t ExtractViews(const LaserBubble& bubble, const Pose2d& base_pose, uint32_t base,
                    const ViewParams& params, std::vector<ViewDirection>* out) {
  const size_t before = out->size();
  const int n = bubble.bins();
  const double bin_rad = 2.0 * M_PI / n;
  // Obstructed: discontinuities between bins m and m + 1 wider than the robot.
  for (int m = 0; m < n; ++m) {
    const double r_minus = bubble.range_m(m), r_plus = bubble.range_m(m + 1);
    if (std::abs(r_plus - r_minus) <= 2.0 * params.robot_radius_m) continue;
    ViewDirection v;
    v.kind = ViewKind::kObstructed;
    v.base = base;
    // The boundary between the two bins.
    v.bearing_rad = WrapAngle(base_pose.yaw_rad + (m + 1) * bin_rad);
    const double mid = 0.5 * (r_plus + r_minus);
    v.cx_m = base_pose.x_m + mid * std::cos(v.bearing_rad);
    v.cy_m = base_pose.y_m + mid * std::sin(v.bearing_rad);
    v.extent_m = std::abs(r_plus - r_minus);
    v.far_side = r_plus > r_minus ? 1 : -1;
    if (!Push(v, out)) return out->size() - before;
  }
  // Open: runs of bins at tau_max, cut into segments no wider than tau_d. Start at a closed bin
  // so that a run is not split at bin 0 (an all-open bubble starts anywhere).
  int start = 0;
  while (start < n && bubble.open(start)) ++start;
  const bool all_open = start == n;
  if (all_open) start = 0;
  const int max_bins = std::max(1, static_cast<int>(std::floor(params.tau_d_rad / bin_rad)));
  int i = 0;
  while (i < n) {
    const int b = start + i;
    if (!bubble.open(b) && !all_open) {
      ++i;
      continue;
    }
    int len = 0;
    while (i + len < n && (all_open || bubble.open(start + i + len))) ++len;
    const int pieces = (len + max_bins - 1) / max_bins;
    for (int p = 0; p < pieces; ++p) {
      const int first = i + p * len / pieces, last = i + (p + 1) * len / pieces;  // [first, last)
      const double width = (last - first) * bin_rad;
      ViewDirection v;
      v.kind = ViewKind::kOpen;
      v.base = base;
      v.bearing_rad = WrapAngle(base_pose.yaw_rad + (start + first) * bin_rad + 0.5 * width);
      v.cx_m = base_pose.x_m + bubble.max_range_m() * std::cos(v.bearing_rad);
      v.cy_m = base_pose.y_m + bubble.max_range_m() * std::sin(v.bearing_rad);
      v.extent_m = 2.0 * bubble.max_range_m() * std::sin(0.5 * width);
      v.half_width_rad = 0.5 * width;
      if (!Push(v, out)) return out->size() - before;
    }
    i += len;
  }
  return out->size() - before;
}

}  // namespace toponav::algorithms
