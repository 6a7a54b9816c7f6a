#include "algorithms/navigation/potential.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {
namespace {

// The bearings that go deeper into none of a set of disks the robot is inside: for each, the
// half circle within pi/2 of its outward normal. Their intersection is one arc or empty, kept in
// unwrapped angles [lo, hi] (hi - lo <= pi).
class EscapeArc {
 public:
  void Keep(double normal_rad) {
    if (!any_) {
      any_ = true;
      lo_ = normal_rad - M_PI / 2.0;
      hi_ = normal_rad + M_PI / 2.0;
      return;
    }
    const double mid = 0.5 * (lo_ + hi_);
    const double c = mid + WrapAngle(normal_rad - mid);
    lo_ = std::max(lo_, c - M_PI / 2.0);
    hi_ = std::min(hi_, c + M_PI / 2.0);
  }
  bool empty() const { return !any_ || lo_ > hi_; }
  // The bearing of the arc nearest `bearing_rad`.
  double Nearest(double bearing_rad) const {
    const double mid = 0.5 * (lo_ + hi_);
    const double b = mid + WrapAngle(bearing_rad - mid);
    return WrapAngle(std::clamp(b, lo_, hi_));
  }

 private:
  bool any_ = false;
  double lo_ = 0.0, hi_ = 0.0;
};

}  // namespace

GradientResult NegativeGradientBearing(double x_m, double y_m, const Pose2d& waypoint,
                                       std::span<const Disk> obstacles,
                                       const PotentialParams& params) {
  GradientResult out;
  const double dx = waypoint.x_m - x_m, dy = waypoint.y_m - y_m;
  const double d2 = std::max(dx * dx + dy * dy, 1e-12);
  const double b = std::atan2(dy, dx);
  const double h = 1.0 - std::cos(b - waypoint.yaw_rad);
  const double a = params.eta1 + params.eta2 * h;
  // grad ln gamma
  double gx = -2.0 * dx / d2, gy = -2.0 * dy / d2;
  const double tang = params.eta2 * std::sin(b - waypoint.yaw_rad) / (d2 * a);
  gx += tang * dy;
  gy += tang * -dx;
  gx *= params.k;
  gy *= params.k;
  // minus grad ln beta
  const double big_s = params.influence_m * params.influence_m;
  double deepest = std::numeric_limits<double>::infinity();
  double escape_x = 0.0, escape_y = 0.0;
  EscapeArc arc;
  for (const Disk& o : obstacles) {
    const double ox = x_m - o.x_m, oy = y_m - o.y_m;
    const double reach = params.robot_radius_m + o.r_m + params.margin_m;
    const double s = ox * ox + oy * oy - reach * reach;
    if (s > 25.0 * big_s) continue;
    if (s <= 0.0) {
      out.blocked = true;
      arc.Keep(std::atan2(oy, ox));
      if (s < deepest) {
        deepest = s;
        escape_x = ox, escape_y = oy;
      }
      continue;
    }
    const double w = 2.0 * big_s / (s * (s + big_s));
    gx -= w * ox;
    gy -= w * oy;
  }
  if (out.blocked) {
    // Inside: the shortest way out of the deepest disk, or, when that goes deeper into another
    // disk the robot is in, the nearest bearing that deepens none; when every bearing deepens
    // one (wedged between opposite sides), the shortest way out of the deepest.
    const double out_of_deepest = std::atan2(escape_y, escape_x);
    out.bearing_rad = arc.empty() ? out_of_deepest : arc.Nearest(out_of_deepest);
    return out;
  }
  out.bearing_rad = std::atan2(-gy, -gx);
  return out;
}

double LogPhiHat(double x_m, double y_m, const Pose2d& waypoint, std::span<const Disk> obstacles,
                 const PotentialParams& params) {
  const double dx = waypoint.x_m - x_m, dy = waypoint.y_m - y_m;
  const double d2 = dx * dx + dy * dy;
  const double h = 1.0 - std::cos(std::atan2(dy, dx) - waypoint.yaw_rad);
  double log_phi = params.k * std::log(std::max(d2, 1e-300) * (params.eta1 + params.eta2 * h));
  const double big_s = params.influence_m * params.influence_m;
  for (const Disk& o : obstacles) {
    const double ox = x_m - o.x_m, oy = y_m - o.y_m;
    const double reach = params.robot_radius_m + o.r_m + params.margin_m;
    const double s = ox * ox + oy * oy - reach * reach;
    if (s <= 0.0) return std::numeric_limits<double>::infinity();
    if (s > 25.0 * big_s) continue;
    log_phi -= std::log(s / (s + big_s));
  }
  return log_phi;
}

}  // namespace toponav::algorithms
