#include "algorithms/exploration/local_decisions.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

LocalDecider::LocalDecider(const BubbleParams& bubble, const LocalParams& params)
    : bubble_params_(bubble),
      params_(params),
      kappa_(static_cast<size_t>(std::max(8, bubble.bins))),
      moved_(bubble) {}

void LocalDecider::MarkRange(const LaserBubble& b, double from_rad, double to_rad) {
  const double bin_rad = 2.0 * M_PI / b.bins();
  const int count =
      std::min(b.bins(), static_cast<int>(std::ceil((to_rad - from_rad) / bin_rad)) + 1);
  const int first = b.BinOf(from_rad);
  for (int i = 0; i < count; ++i) kappa_[static_cast<size_t>(b.Wrap(first + i))] = 1;
}

void LocalDecider::MarkCandidates(const LaserBubble& b, const Pose2d& x, uint32_t base,
                                  std::span<const ViewDirection> unexplored) {
  std::fill(kappa_.begin(), kappa_.end(), 0);
  for (const ViewDirection& e : unexplored) {
    if (e.base != base) {
      const double f = std::atan2(e.cy_m - x.y_m, e.cx_m - x.x_m) - x.yaw_rad;
      MarkRange(b, f - 0.5 * params_.tau_u_rad, f + 0.5 * params_.tau_u_rad);
      continue;
    }
    const double f = e.bearing_rad - x.yaw_rad;
    if (e.kind == ViewKind::kOpen) {
      MarkRange(b, f - e.half_width_rad, f + e.half_width_rad);
    } else if (e.far_side > 0) {
      MarkRange(b, f + params_.eps_minus_rad, f + params_.eps_plus_rad);
    } else {
      MarkRange(b, f - params_.eps_plus_rad, f - params_.eps_minus_rad);
    }
  }
}

bool LocalDecider::Explored(const LaserBubble& b, const Pose2d& x, uint32_t base, int bin,
                            std::span<const Pose2d> bases, std::span<const double> taken,
                            bool overlap_test) const {
  if (b.range_m(bin) < params_.robot_radius_m + params_.tau_s_m) return true;
  const double f = x.yaw_rad + b.BinBearing(bin);
  for (double t : taken) {
    if (std::abs(WrapAngle(f - t)) < 0.5 * params_.tau_u_rad) return true;
  }
  if (!overlap_test) return false;
  const double ux = std::cos(f), uy = std::sin(f);
  const int steps = std::max(1, static_cast<int>(std::floor(b.max_range_m() / params_.tau_s_m)));
  for (size_t j = 0; j < bases.size(); ++j) {
    if (j == base) continue;
    const Pose2d& c = bases[j];
    if (std::hypot(c.x_m - x.x_m, c.y_m - x.y_m) > b.max_range_m() + steps * params_.tau_p_m) {
      continue;
    }
    for (int n = 1; n <= steps; ++n) {
      const double px = x.x_m + n * params_.tau_s_m * ux, py = x.y_m + n * params_.tau_s_m * uy;
      if (std::hypot(px - c.x_m, py - c.y_m) < n * params_.tau_p_m) return true;
    }
  }
  return false;
}

double LocalDecider::ClearLength(const LaserBubble& b, double bearing_robot_rad) const {
  const double ux = std::cos(bearing_robot_rad), uy = std::sin(bearing_robot_rad);
  const double half = params_.robot_radius_m + params_.clearance_m;
  double clear = b.RangeAlong(bearing_robot_rad);
  for (int i = 0; i < b.bins(); ++i) {
    if (b.open(i)) continue;
    const double a = b.BinBearing(i), r = b.range_m(i);
    const double px = r * std::cos(a), py = r * std::sin(a);
    const double along = px * ux + py * uy;
    const double lateral = std::abs(px * uy - py * ux);
    if (along < 0.0 || lateral >= half) continue;
    // The disk touches the return when its centre is this far along.
    clear = std::min(clear, along - std::sqrt(half * half - lateral * lateral) + half);
  }
  return std::max(0.0, clear);
}

double LocalDecider::Utility(const LaserBubble& b, const Pose2d& x, double bearing_rad,
                             std::span<const ViewDirection> unexplored) {
  const Pose2d moved = StepFrom(x, bearing_rad);
  b.TransformOptimistic(x, moved, &moved_);
  double xi = 0.0;
  for (const ViewDirection& e : unexplored) {
    if (Visible(moved_, moved, e.cx_m, e.cy_m)) xi += e.extent_m;
  }
  return xi;
}

void LocalDecider::CountAttempts(const LaserBubble& b, const Pose2d& x, double bearing_rad,
                                 std::span<ViewDirection> unexplored) {
  const Pose2d moved = StepFrom(x, bearing_rad);
  b.TransformOptimistic(x, moved, &moved_);
  for (ViewDirection& e : unexplored) {
    if (Visible(moved_, moved, e.cx_m, e.cy_m) && e.attempts < 255) ++e.attempts;
  }
}

void LocalDecider::AddComponent(const LaserBubble& b, const Pose2d& x, int first, int len,
                                double step_m, std::span<const ViewDirection> unexplored,
                                std::vector<MoveDirection>* out) {
  const double bin_rad = 2.0 * M_PI / b.bins();
  if (len * bin_rad < params_.tau_l_rad) return;  // too narrow for a passage
  const int pieces = std::max(1, static_cast<int>(std::ceil(len * bin_rad / params_.tau_u_rad)));
  for (int p = 0; p < pieces && out->size() < out->capacity(); ++p) {
    const int lo = first + p * len / pieces, hi = first + (p + 1) * len / pieces;
    // u(A): the piece's mean direction when the robot can pass there and nothing better is in
    // the piece; we also try every sample_step_rad of the piece and keep the passable direction
    // of the highest utility (ties: the one nearest the mean). A wide component that holds a
    // door is otherwise cut into pieces whose means all point at walls.
    const double centre = lo + 0.5 * (hi - lo);
    const int step = std::max(1, static_cast<int>(std::lround(params_.sample_step_rad / bin_rad)));
    MoveDirection best;
    double best_offset = 1e9;
    bool found = false;
    for (int off = 0; off <= (hi - lo) / 2 + step; off += step) {
      for (int sign : {1, -1}) {
        const double bin = centre + sign * off;
        if (bin < lo || bin > hi || (off == 0 && sign < 0)) continue;
        const double robot_bearing = WrapAngle(bin * bin_rad);
        // The passage check: the first step (tau_s, or short_step_m) + 2 rho_r clear of every
        // return.
        const double clear_m = ClearLength(b, robot_bearing);
        if (clear_m < step_m + 2.0 * params_.robot_radius_m) continue;
        MoveDirection d;
        d.bearing_rad = WrapAngle(x.yaw_rad + robot_bearing);
        d.free_m = clear_m;
        d.utility = Utility(b, x, d.bearing_rad, unexplored);
        if (!found || d.utility > best.utility ||
            (d.utility == best.utility && off < best_offset)) {
          best = d;
          best_offset = off;
          found = true;
        }
      }
    }
    if (found && best.utility > 0.0 && best.utility >= params_.min_utility_m) out->push_back(best);
  }
}

size_t LocalDecider::Decide(const LaserBubble& b, const Pose2d& x, uint32_t base,
                            std::span<const ViewDirection> unexplored,
                            std::span<const Pose2d> bases, std::span<const double> taken,
                            std::vector<MoveDirection>* out, DecisionPass pass) {
  out->clear();
  const bool overlap_test = pass == DecisionPass::kFull;
  const double step_m = pass == DecisionPass::kShortStep
                            ? std::min(params_.short_step_m, params_.tau_s_m)
                            : params_.tau_s_m;
  MarkCandidates(b, x, base, unexplored);
  const int n = b.bins();
  for (int i = 0; i < n; ++i) {
    if (kappa_[static_cast<size_t>(i)] && Explored(b, x, base, i, bases, taken, overlap_test)) {
      kappa_[static_cast<size_t>(i)] = 0;
    }
  }
  // Components on the ring, starting after a zero bin so that none is split at bin 0.
  int start = 0;
  while (start < n && kappa_[static_cast<size_t>(start)]) ++start;
  if (start == n) {
    AddComponent(b, x, 0, n, step_m, unexplored, out);
  } else {
    int i = 0;
    while (i < n) {
      if (!kappa_[static_cast<size_t>(b.Wrap(start + i))]) {
        ++i;
        continue;
      }
      int len = 0;
      while (i + len < n && kappa_[static_cast<size_t>(b.Wrap(start + i + len))]) ++len;
      AddComponent(b, x, start + i, len, step_m, unexplored, out);
      i += len;
    }
  }
  std::sort(out->begin(), out->end(), [](const MoveDirection& a, const MoveDirection& c) {
    return a.utility > c.utility || (a.utility == c.utility && a.bearing_rad < c.bearing_rad);
  });
  return out->size();
}

}  // namespace toponav::algorithms
