// Merging the front and rear laser scans into one 360 degree point set in base_link, with the
// robot's motion during the scan compensated.
//
// Reading i of a scan received at t_rx was measured at t_i = t_rx - (n - 1 - i) * dt_step. With
// the robot's velocity (v, w) held constant over the scan, the robot at t_i relative to the
// robot at t_ref (the merge time) is the arc pose
//     tau = t_i - t_ref,  yaw = w tau,  x = v sin(w tau) / w,  y = v (1 - cos(w tau)) / w
// (x = v tau, y = 0 when w -> 0). The point p_s in the sensor frame maps to base_link(t_ref) as
//     p = T_ref_from_i * T_base_from_sensor * p_s.
// Non-finite ranges (the URG's error codes) and ranges outside [range_min, range_max] are dropped.
#pragma once

#include <cstddef>
#include <span>

#include "algorithms/geometry/pose2d.h"

namespace toponav::algorithms {

struct ScanGeometry {
  double angle_min_rad = 0.0;
  double angle_increment_rad = 0.0;
  double time_increment_s = 0.0;
  double range_min_m = 0.02;
  double range_max_m = 5.6;
};

struct Motion {
  double v_mps = 0.0;
  double omega_radps = 0.0;
};

// Appends the scan's valid points to (xs, ys) from index `offset`; returns the new count.
// `age_s` = t_ref - t_rx (>= 0 when the scan was received before the merge time).
size_t AppendScanPoints(std::span<const float> ranges_m, const ScanGeometry& geometry,
                        const Pose2d& base_from_sensor, const Motion& motion, double age_s,
                        std::span<float> xs, std::span<float> ys, size_t offset);

}  // namespace toponav::algorithms
