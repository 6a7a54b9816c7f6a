#include "algorithms/navigation/covering_disks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {

namespace {

// Emits one disk over points [begin, end) of a segment.
Disk EnclosingDisk(std::span<const float> xs, std::span<const float> ys, size_t begin, size_t end,
                   double min_radius_m, int64_t stamp_ns) {
  double min_x = xs[begin], max_x = xs[begin], min_y = ys[begin], max_y = ys[begin];
  for (size_t k = begin + 1; k < end; ++k) {
    min_x = std::min<double>(min_x, xs[k]);
    max_x = std::max<double>(max_x, xs[k]);
    min_y = std::min<double>(min_y, ys[k]);
    max_y = std::max<double>(max_y, ys[k]);
  }
  Disk d;
  d.x_m = 0.5 * (min_x + max_x);
  d.y_m = 0.5 * (min_y + max_y);
  double r2 = 0.0;
  for (size_t k = begin; k < end; ++k) {
    const double dx = xs[k] - d.x_m, dy = ys[k] - d.y_m;
    r2 = std::max(r2, dx * dx + dy * dy);
  }
  d.r_m = std::max(min_radius_m, std::sqrt(r2));
  d.stamp_ns = stamp_ns;
  return d;
}

}  // namespace

size_t CoverWithDisks(std::span<const float> xs, std::span<const float> ys,
                      std::span<const size_t> breaks, const CoveringParams& params,
                      int64_t stamp_ns, std::span<Disk> out) {
  const size_t n = std::min(xs.size(), ys.size());
  size_t count = 0;
  size_t next_break = 0;
  size_t i = 0;
  const double max_gap2 = 4.0 * params.rho_max_m * params.rho_max_m;
  while (i < n && count < out.size()) {
    // One disk from point i: grow while the box fits and the segment continues.
    double min_x = xs[i], max_x = xs[i], min_y = ys[i], max_y = ys[i];
    size_t j = i + 1;
    while (next_break < breaks.size() && breaks[next_break] <= i) ++next_break;
    for (; j < n; ++j) {
      if (next_break < breaks.size() && breaks[next_break] == j) break;
      const double q0 = std::hypot(xs[j - 1], ys[j - 1]);
      const double q1 = std::hypot(xs[j], ys[j]);
      if (q0 + q1 <= 0.0 || std::abs(q0 - q1) / (q0 + q1) > params.tau_d) break;
      const double gx = xs[j] - xs[j - 1], gy = ys[j] - ys[j - 1];
      if (gx * gx + gy * gy > max_gap2) break;
      const double nx0 = std::min<double>(min_x, xs[j]), nx1 = std::max<double>(max_x, xs[j]);
      const double ny0 = std::min<double>(min_y, ys[j]), ny1 = std::max<double>(max_y, ys[j]);
      if (0.5 * std::hypot(nx1 - nx0, ny1 - ny0) > params.rho_max_m) break;
      min_x = nx0, max_x = nx1, min_y = ny0, max_y = ny1;
    }
    out[count++] = EnclosingDisk(xs, ys, i, j, params.min_radius_m, stamp_ns);
    i = j;
  }
  return count;
}

int PolarScan::Bin(double bearing_rad) {
  double u = bearing_rad / (2.0 * M_PI);
  u -= std::floor(u);
  return std::min(kBins - 1, static_cast<int>(u * kBins));
}

void PolarScan::Build(std::span<const float> xs, std::span<const float> ys) {
  std::fill(std::begin(range_m_), std::end(range_m_), std::numeric_limits<float>::infinity());
  points_ = std::min(xs.size(), ys.size());
  for (size_t k = 0; k < points_; ++k) {
    const int b = Bin(std::atan2(ys[k], xs[k]));
    range_m_[b] = std::min(range_m_[b], std::hypot(xs[k], ys[k]));
  }
}

double PolarScan::RangeAt(double bearing_rad, double half_width_rad) const {
  const int span = static_cast<int>(std::ceil(half_width_rad / (2.0 * M_PI) * kBins));
  const int centre = Bin(bearing_rad);
  float r = std::numeric_limits<float>::infinity();
  for (int k = -span; k <= span; ++k) r = std::min(r, range_m_[(centre + k + kBins) % kBins]);
  return r;
}

bool PolarScan::Visible(double x_m, double y_m, double body_m) const {
  const double d = std::hypot(x_m, y_m);
  if (d < 1e-6) return true;
  const double half = d > body_m ? std::asin(body_m / d) : M_PI / 2;
  return RangeAt(std::atan2(y_m, x_m), half) > d;
}

}  // namespace toponav::algorithms
