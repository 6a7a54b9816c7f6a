#include "algorithms/places/visual_connectivity.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

double Visibility(const DepthView& a, const DepthView& b, const ConnectivityParams& params) {
  const size_t na = a.depths_m.size(), nb = b.depths_m.size();
  if (na == 0 || nb == 0) return 1.0;
  const double step_a = 2.0 * M_PI / static_cast<double>(na);
  const double bins_per_rad_b = static_cast<double>(nb) / (2.0 * M_PI);
  int counted = 0, seen = 0;
  for (size_t i = 0; i < na; ++i) {
    const double r = a.depths_m[i];
    if (!(r < params.max_range_m)) continue;  // open: no wall there
    const double th = a.pose.yaw_rad + a.bin0_rad + step_a * static_cast<double>(i);
    const double dx = a.pose.x_m + r * std::cos(th) - b.pose.x_m;
    const double dy = a.pose.y_m + r * std::sin(th) - b.pose.y_m;
    const double rb = std::hypot(dx, dy);
    if (!(rb < params.max_range_m)) continue;  // beyond b's range: no evidence either way
    ++counted;
    double bearing = std::atan2(dy, dx) - b.pose.yaw_rad - b.bin0_rad;
    bearing -= 2.0 * M_PI * std::floor(bearing / (2.0 * M_PI));
    const auto j =
        static_cast<size_t>(std::lround(bearing * bins_per_rad_b)) % nb;  // nearest bin centre
    if (rb <= b.depths_m[j] + params.margin_m) ++seen;
  }
  return counted > 0 ? static_cast<double>(seen) / counted : 1.0;
}

double Connectivity(const DepthView& a, const DepthView& b, const ConnectivityParams& params) {
  return std::min(Visibility(a, b, params), Visibility(b, a, params));
}

}  // namespace toponav::algorithms
