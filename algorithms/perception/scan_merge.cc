#include "algorithms/perception/scan_merge.h"

#include <cmath>

namespace toponav::algorithms {

size_t AppendScanPoints(std::span<const float> ranges_m, const ScanGeometry& g, const Pose2d& mount,
                        const Motion& motion, double age_s, std::span<float> xs,
                        std::span<float> ys, size_t offset) {
  const size_t n = ranges_m.size();
  const double cm = std::cos(mount.yaw_rad), sm = std::sin(mount.yaw_rad);
  size_t k = offset;
  for (size_t i = 0; i < n && k < xs.size() && k < ys.size(); ++i) {
    const double r = ranges_m[i];
    if (!std::isfinite(r) || r < g.range_min_m || r > g.range_max_m) continue;
    const double a = g.angle_min_rad + static_cast<double>(i) * g.angle_increment_rad;
    // Sensor -> base_link at the reading's time.
    const double sx = r * std::cos(a), sy = r * std::sin(a);
    const double bx = mount.x_m + cm * sx - sm * sy;
    const double by = mount.y_m + sm * sx + cm * sy;
    // base_link at t_i -> base_link at t_ref (tau <= 0: the reading is in the past).
    const double tau = -(age_s + static_cast<double>(n - 1 - i) * g.time_increment_s);
    const double yaw = motion.omega_radps * tau;
    double dx = motion.v_mps * tau, dy = 0.0;
    if (std::abs(motion.omega_radps) > 1e-6) {
      dx = motion.v_mps * std::sin(yaw) / motion.omega_radps;
      dy = motion.v_mps * (1.0 - std::cos(yaw)) / motion.omega_radps;
    }
    const double c = std::cos(yaw), s = std::sin(yaw);
    xs[k] = static_cast<float>(dx + c * bx - s * by);
    ys[k] = static_cast<float>(dy + s * bx + c * by);
    ++k;
  }
  return k;
}

}  // namespace toponav::algorithms
