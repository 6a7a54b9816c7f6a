#include "algorithms/exploration/laser_bubble.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

LaserBubble::LaserBubble(const BubbleParams& params)
    : params_(params), range_m_(static_cast<size_t>(std::max(8, params.bins))) {
  Reset();
}

void LaserBubble::Reset() { std::fill(range_m_.begin(), range_m_.end(), params_.max_range_m); }

double LaserBubble::BinBearing(int bin) const {
  return WrapAngle((Wrap(bin) + 0.5) * 2.0 * M_PI / bins());
}

int LaserBubble::BinOf(double bearing_rad) const {
  double a = std::fmod(bearing_rad, 2.0 * M_PI);
  if (a < 0.0) a += 2.0 * M_PI;
  return Wrap(static_cast<int>(a * bins() / (2.0 * M_PI)));
}

void LaserBubble::AddPoint(double x_m, double y_m) {
  const double r = std::hypot(x_m, y_m);
  if (!(r > 0.0) || r >= params_.max_range_m) return;
  double& bin = range_m_[static_cast<size_t>(BinOf(std::atan2(y_m, x_m)))];
  bin = std::min(bin, r);
}

void LaserBubble::Build(std::span<const float> xs, std::span<const float> ys) {
  Reset();
  const size_t n = std::min(xs.size(), ys.size());
  for (size_t i = 0; i < n; ++i) AddPoint(xs[i], ys[i]);
}

void LaserBubble::Build(std::span<const double> xs, std::span<const double> ys) {
  Reset();
  const size_t n = std::min(xs.size(), ys.size());
  for (size_t i = 0; i < n; ++i) AddPoint(xs[i], ys[i]);
}

void LaserBubble::TransformOptimistic(const Pose2d& from, const Pose2d& to,
                                      LaserBubble* out) const {
  out->Reset();
  const Pose2d rel = Between(to, from);  // `from` in the frame of `to`
  const double c = std::cos(rel.yaw_rad), s = std::sin(rel.yaw_rad);
  for (int i = 0; i < bins(); ++i) {
    if (open(i)) continue;
    const double a = BinBearing(i), r = range_m_[static_cast<size_t>(i)];
    const double px = r * std::cos(a), py = r * std::sin(a);
    out->AddPoint(rel.x_m + c * px - s * py, rel.y_m + s * px + c * py);
  }
}

bool Visible(const LaserBubble& bubble, const Pose2d& base, double cx_m, double cy_m) {
  const double dx = cx_m - base.x_m, dy = cy_m - base.y_m;
  const double d = std::hypot(dx, dy);
  if (d < 1e-9) return true;
  return bubble.RangeAlong(std::atan2(dy, dx) - base.yaw_rad) > d;
}

}  // namespace toponav::algorithms
