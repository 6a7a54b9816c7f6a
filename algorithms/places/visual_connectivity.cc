#include "algorithms/places/visual_connectivity.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace toponav::algorithms {

size_t ViewReturns(const DepthView& v, const ConnectivityParams& params, std::span<float> xs,
                   std::span<float> ys) {
  const size_t n = std::min({v.depths_m.size(), xs.size(), ys.size()});
  const double step = 2.0 * M_PI / static_cast<double>(std::max<size_t>(1, v.depths_m.size()));
  size_t out = 0;
  for (size_t i = 0; i < n; ++i) {
    const double r = v.depths_m[i];
    if (!(r < params.max_range_m)) continue;  // open: no wall there
    const double th = v.pose.yaw_rad + v.bin0_rad + step * static_cast<double>(i);
    xs[out] = static_cast<float>(v.pose.x_m + r * std::cos(th));
    ys[out] = static_cast<float>(v.pose.y_m + r * std::sin(th));
    ++out;
  }
  return out;
}

double VisibilityOfReturns(std::span<const float> xs, std::span<const float> ys, const DepthView& b,
                           const ConnectivityParams& params) {
  const size_t nb = b.depths_m.size();
  if (nb == 0) return 1.0;
  const double bins_per_rad = static_cast<double>(nb) / (2.0 * M_PI);
  const double range2 = params.max_range_m * params.max_range_m;
  int counted = 0, seen = 0;
  for (size_t i = 0; i < std::min(xs.size(), ys.size()); ++i) {
    const double dx = xs[i] - b.pose.x_m, dy = ys[i] - b.pose.y_m;
    const double rb2 = dx * dx + dy * dy;
    if (!(rb2 < range2)) continue;  // beyond b's range: no evidence either way
    ++counted;
    double bearing = std::atan2(dy, dx) - b.pose.yaw_rad - b.bin0_rad;
    bearing -= 2.0 * M_PI * std::floor(bearing / (2.0 * M_PI));
    const auto j = static_cast<size_t>(std::lround(bearing * bins_per_rad)) % nb;  // nearest bin
    const double db = b.depths_m[j] + params.margin_m;
    if (rb2 <= db * db) ++seen;
  }
  return counted > 0 ? static_cast<double>(seen) / counted : 1.0;
}

double Visibility(const DepthView& a, const DepthView& b, const ConnectivityParams& params) {
  std::vector<float> xs(a.depths_m.size()), ys(a.depths_m.size());
  const size_t n = ViewReturns(a, params, xs, ys);
  return VisibilityOfReturns(std::span<const float>(xs.data(), n),
                             std::span<const float>(ys.data(), n), b, params);
}

double Connectivity(const DepthView& a, const DepthView& b, const ConnectivityParams& params) {
  return std::min(Visibility(a, b, params), Visibility(b, a, params));
}

}  // namespace toponav::algorithms
