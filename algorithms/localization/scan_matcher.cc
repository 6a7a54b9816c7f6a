#include "algorithms/localization/scan_matcher.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

namespace {

constexpr size_t kMaxDisks = 2048;
constexpr int kNormalSpan = 8;  // neighbours on each side along the scan

// The translation direction the refinement's information h leaves unconstrained, if any: the
// smaller eigenvalue of h's translation block with the heading marginalized out (the Schur
// complement h_tt - h_ty h_yy^-1 h_yt) below min_info. `free_translation` when both are.
struct Degeneracy {
  double min_info = 0.0;  // the smaller eigenvalue
  bool degenerate = false;
  bool free_translation = false;
  Eigen::Vector2d v = Eigen::Vector2d::Zero();  // unit, the unconstrained direction
};

Degeneracy FindDegeneracy(const Eigen::Matrix3d& h, double min_info) {
  Degeneracy d;
  Eigen::Matrix2d ht = h.topLeftCorner<2, 2>();
  if (h(2, 2) > 1e-12) ht -= h.topRightCorner<2, 1>() * h.bottomLeftCorner<1, 2>() / h(2, 2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(ht);
  d.min_info = eig.eigenvalues()[0];
  d.v = eig.eigenvectors().col(0).normalized();
  if (d.min_info >= min_info) return d;
  d.degenerate = true;
  d.free_translation = eig.eigenvalues()[1] < min_info;
  return d;
}

// The basis of the directions a step may take: x, y, yaw, or the constrained translation
// direction (perpendicular to d.v) and yaw.
Eigen::Matrix<double, 3, 2> ConstrainedBasis(const Degeneracy& d) {
  Eigen::Matrix<double, 3, 2> b = Eigen::Matrix<double, 3, 2>::Zero();
  b(0, 0) = -d.v.y();
  b(1, 0) = d.v.x();
  b(2, 1) = 1.0;
  return b;
}

}  // namespace

ScanMatcher::ScanMatcher(const ScanMatchParams& params)
    : params_(params),
      fx_(params.max_points),
      fy_(params.max_points),
      ref_disks_(kMaxDisks),
      cur_disks_(kMaxDisks),
      ref_dx_(kMaxDisks),
      ref_dy_(kMaxDisks),
      ref_disk_hash_(kMaxDisks),
      ref_x_(params.max_points),
      ref_y_(params.max_points),
      ref_nx_(params.max_points),
      ref_ny_(params.max_points),
      ref_normal_ok_(params.max_points),
      ref_hash_(params.max_points),
      cur_x_(params.max_points),
      cur_y_(params.max_points),
      moved_x_(kMaxDisks),
      moved_y_(kMaxDisks) {}

bool ScanMatcher::SetReference(std::span<const double> xs, std::span<const double> ys) {
  ref_n_ = std::min({xs.size(), ys.size(), params_.max_points});
  for (size_t i = 0; i < ref_n_; ++i) {
    ref_x_[i] = xs[i];
    ref_y_[i] = ys[i];
    fx_[i] = static_cast<float>(xs[i]);
    fy_[i] = static_cast<float>(ys[i]);
  }
  ref_disk_n_ = CoverWithDisks({fx_.data(), ref_n_}, {fy_.data(), ref_n_}, {}, params_.covering, 0,
                               ref_disks_);
  for (size_t i = 0; i < ref_disk_n_; ++i) {
    ref_dx_[i] = ref_disks_[i].x_m;
    ref_dy_[i] = ref_disks_[i].y_m;
  }
  ref_disk_hash_.Build({ref_dx_.data(), ref_disk_n_}, {ref_dy_.data(), ref_disk_n_},
                       params_.match_m);
  ref_cover_.Build({}, {}, -1.0);  // built for the search's radius in BestHeading
  ref_hash_.Build({ref_x_.data(), ref_n_}, {ref_y_.data(), ref_n_}, params_.correspond_min_m);
  ComputeNormals();
  return ref_n_ >= 10 && ref_disk_n_ > 0;
}

bool ScanMatcher::SetCurrent(std::span<const double> xs, std::span<const double> ys) {
  const size_t n = std::min({xs.size(), ys.size(), params_.max_points});
  const double spacing2 = params_.refine_spacing_m * params_.refine_spacing_m;
  cur_n_ = 0;
  for (size_t i = 0; i < n; ++i) {
    fx_[i] = static_cast<float>(xs[i]);
    fy_[i] = static_cast<float>(ys[i]);
    // The refinement's points: in scan order, each at least refine_spacing_m from the last kept.
    if (cur_n_ > 0) {
      const double dx = xs[i] - cur_x_[cur_n_ - 1], dy = ys[i] - cur_y_[cur_n_ - 1];
      if (dx * dx + dy * dy < spacing2) continue;
    }
    cur_x_[cur_n_] = xs[i];
    cur_y_[cur_n_] = ys[i];
    ++cur_n_;
  }
  point_weight_ = static_cast<double>(n) / static_cast<double>(std::max<size_t>(1, cur_n_));
  cur_disk_n_ =
      CoverWithDisks({fx_.data(), n}, {fy_.data(), n}, {}, params_.covering, 0, cur_disks_);
  return cur_n_ >= 10 && cur_disk_n_ > 0;
}

void ScanMatcher::ComputeNormals() {
  const double r2 = params_.normal_radius_m * params_.normal_radius_m;
  for (size_t i = 0; i < ref_n_; ++i) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int n = 0;
    const size_t lo = i >= kNormalSpan ? i - kNormalSpan : 0;
    const size_t hi = std::min(ref_n_ - 1, i + kNormalSpan);
    for (size_t j = lo; j <= hi; ++j) {
      const double dx = ref_x_[j] - ref_x_[i], dy = ref_y_[j] - ref_y_[i];
      if (dx * dx + dy * dy > r2) continue;
      sx += ref_x_[j];
      sy += ref_y_[j];
      sxx += ref_x_[j] * ref_x_[j];
      syy += ref_y_[j] * ref_y_[j];
      sxy += ref_x_[j] * ref_y_[j];
      ++n;
    }
    ref_normal_ok_[i] = 0;
    if (n < 3) continue;
    const double mx = sx / n, my = sy / n;
    const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
    // Eigen-decomposition of the 2x2 covariance: the normal is the smaller eigenvalue's vector.
    const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
    const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
    const double l_small = tr / 2 - disc, l_big = tr / 2 + disc;
    if (l_big <= 0.0 || l_small > 0.1 * l_big) continue;  // not a line (a corner or a blob)
    double nx = cxy, ny = l_small - cxx;
    if (std::abs(nx) + std::abs(ny) < 1e-12) {
      nx = l_small - cyy;
      ny = cxy;
    }
    if (std::abs(nx) + std::abs(ny) < 1e-12) {
      nx = cxx < cyy ? 1.0 : 0.0;
      ny = cxx < cyy ? 0.0 : 1.0;
    }
    const double len = std::hypot(nx, ny);
    // Oriented towards the reference's origin: the side of the surface the laser saw.
    const double sign = nx * ref_x_[i] + ny * ref_y_[i] > 0.0 ? -1.0 : 1.0;
    ref_nx_[i] = sign * nx / len;
    ref_ny_[i] = sign * ny / len;
    ref_normal_ok_[i] = 1;
  }
}

bool ScanMatcher::FacesSensor(size_t j, const Pose2d& pose) const {
  return ref_nx_[j] * (pose.x_m - ref_x_[j]) + ref_ny_[j] * (pose.y_m - ref_y_[j]) > 0.0;
}

int ScanMatcher::CountMatches(const Pose2d& robot, double theta, double radius_m) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const bool cover = ref_cover_.radius_m() == radius_m;
  int count = 0;
  for (size_t k = 0; k < cur_disk_n_; ++k) {
    const double dx = moved_x_[k] - robot.x_m, dy = moved_y_[k] - robot.y_m;
    const double x = robot.x_m + c * dx - s * dy, y = robot.y_m + s * dx + c * dy;
    // The cover answers most disks in one lookup, the hash the rest: the same count.
    const RadiusCover::Cell cell = cover ? ref_cover_.At(x, y) : RadiusCover::Cell::kEdge;
    count += cell == RadiusCover::Cell::kInside ||
             (cell == RadiusCover::Cell::kEdge && ref_disk_hash_.AnyWithin(x, y, radius_m));
  }
  return count;
}

double ScanMatcher::BestHeading(const Pose2d& robot, double window_rad, double radius_m) {
  if (ref_cover_.radius_m() != radius_m) {
    ref_cover_.Build({ref_dx_.data(), ref_disk_n_}, {ref_dy_.data(), ref_disk_n_}, radius_m);
  }
  // The middle of the widest plateau of the best count (ties: the plateau nearer 0).
  const int steps = static_cast<int>(std::floor(window_rad / params_.heading_step_rad));
  int best = -1, run = 0, best_run = 0;
  double theta = 0.0, run_start = 0.0;
  for (int k = -steps; k <= steps; ++k) {
    const double t = k * params_.heading_step_rad;
    const int n = CountMatches(robot, t, radius_m);
    if (n > best) {
      best = n;
      run = 1;
      best_run = 1;
      run_start = t;
      theta = t;
    } else if (n == best) {
      if (run == 0) run_start = t;
      ++run;
      if (run > best_run || (run == best_run && std::abs(run_start) < std::abs(theta))) {
        best_run = run;
        theta = run_start + 0.5 * (run - 1) * params_.heading_step_rad;
      }
    } else {
      run = 0;
    }
  }
  return theta;
}

MatchResult ScanMatcher::MatchDisks(const Pose2d& guess) {
  MatchResult out;
  out.disks_current = static_cast<int>(cur_disk_n_);
  out.disks_reference = static_cast<int>(ref_disk_n_);
  out.pose = guess;
  if (cur_disk_n_ == 0 || ref_disk_n_ == 0) return out;
  const double gc = std::cos(guess.yaw_rad), gs = std::sin(guess.yaw_rad);
  for (size_t k = 0; k < cur_disk_n_; ++k) {
    moved_x_[k] = guess.x_m + gc * cur_disks_[k].x_m - gs * cur_disks_[k].y_m;
    moved_y_[k] = guess.y_m + gs * cur_disks_[k].x_m + gc * cur_disks_[k].y_m;
  }
  Pose2d robot = guess;
  int matched = 0;
  double radius = std::max(params_.match_m, params_.match_start_m);
  bool full_search = true;
  for (int it = 0; it < params_.n_max; ++it) {
    // Heading (eq. 4.14, F.7).
    const double theta = BestHeading(
        robot, full_search ? params_.heading_window_rad : params_.local_window_rad, radius);
    full_search = false;
    const double c = std::cos(theta), s = std::sin(theta);
    for (size_t k = 0; k < cur_disk_n_; ++k) {
      const double dx = moved_x_[k] - robot.x_m, dy = moved_y_[k] - robot.y_m;
      moved_x_[k] = robot.x_m + c * dx - s * dy;
      moved_y_[k] = robot.y_m + s * dx + c * dy;
    }
    robot.yaw_rad = WrapAngle(robot.yaw_rad + theta);
    // Translation (eqs. 4.15-4.20).
    double sx = 0.0, sy = 0.0;
    matched = 0;
    for (size_t k = 0; k < cur_disk_n_; ++k) {
      const int j = ref_disk_hash_.Nearest(moved_x_[k], moved_y_[k], radius);
      if (j < 0) continue;
      sx += ref_dx_[j] - moved_x_[k];
      sy += ref_dy_[j] - moved_y_[k];
      ++matched;
    }
    out.iterations = it + 1;
    if (matched == 0) break;
    const double dx = sx / matched, dy = sy / matched;
    for (size_t k = 0; k < cur_disk_n_; ++k) {
      moved_x_[k] += dx;
      moved_y_[k] += dy;
    }
    robot.x_m += dx;
    robot.y_m += dy;
    if (std::hypot(dx, dy) < params_.tau_c_m && theta == 0.0) {
      if (radius <= params_.match_m) break;
      radius = std::max(params_.match_m, 0.6 * radius);
    }
  }
  out.pose = robot;
  out.disks_matched = matched;
  out.ok = matched >= 3 && matched * 4 >= static_cast<int>(std::min(cur_disk_n_, ref_disk_n_));
  return out;
}

size_t ScanMatcher::Correspondences(const Pose2d& pose, double radius_m,
                                    std::span<LineCorrespondence> out) const {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  size_t n = 0;
  for (size_t i = 0; i < cur_n_ && n < out.size(); ++i) {
    const double x = pose.x_m + c * cur_x_[i] - s * cur_y_[i];
    const double y = pose.y_m + s * cur_x_[i] + c * cur_y_[i];
    const int j = ref_hash_.Nearest(x, y, radius_m);
    if (j < 0 || !ref_normal_ok_[j] || !FacesSensor(static_cast<size_t>(j), pose)) continue;
    out[n++] = {cur_x_[i], cur_y_[i], ref_x_[j], ref_y_[j], ref_nx_[j], ref_ny_[j]};
  }
  return n;
}

ScanMatcher::NormalEquations ScanMatcher::Linearize(const Pose2d& pose, double radius_m) const {
  NormalEquations eq;
  const double huber = params_.huber_m;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  for (size_t i = 0; i < cur_n_; ++i) {
    const double px = cur_x_[i], py = cur_y_[i];
    const double x = pose.x_m + c * px - s * py, y = pose.y_m + s * px + c * py;
    const int j = ref_hash_.Nearest(x, y, radius_m);
    if (j < 0 || !ref_normal_ok_[j] || !FacesSensor(static_cast<size_t>(j), pose)) continue;
    const double nx = ref_nx_[j], ny = ref_ny_[j];
    const double r = nx * (x - ref_x_[j]) + ny * (y - ref_y_[j]);
    const double w = std::abs(r) <= huber ? 1.0 : huber / std::abs(r);
    const Eigen::Vector3d jac(nx, ny, nx * (-s * px - c * py) + ny * (c * px - s * py));
    eq.h += w * jac * jac.transpose();
    eq.g += w * jac * r;
    eq.sum_wr2 += w * r * r;
    ++eq.used;
    if (std::abs(r) < 3.0 * huber) ++eq.inliers;
  }
  return eq;
}

MatchResult ScanMatcher::Refine(const Pose2d& start) {
  MatchResult out;
  out.pose = start;
  out.points = static_cast<int>(cur_n_);
  Pose2d pose = start;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  double sum_wr2 = 0.0;
  int used = 0;
  Degeneracy degeneracy;
  // With a degenerate h: the constrained directions b and the information along them, b^T h b.
  Eigen::Matrix<double, 3, 2> b = Eigen::Matrix<double, 3, 2>::Zero();
  Eigen::Matrix2d hr = Eigen::Matrix2d::Identity();
  for (int it = 0; it < params_.refine_iterations; ++it) {
    const double frac = std::min(1.0, it / (0.5 * params_.refine_iterations));
    const double radius =
        params_.correspond_m + frac * (params_.correspond_min_m - params_.correspond_m);
    const NormalEquations eq = Linearize(pose, radius);
    h = eq.h;
    const Eigen::Vector3d& g = eq.g;
    sum_wr2 = eq.sum_wr2;
    used = eq.used;
    out.inliers = eq.inliers;
    out.iterations = it + 1;
    if (used < 6) {
      out.ok = false;
      return out;
    }
    // The information in the whole scan's points' worth (each kept point stands for
    // point_weight_ of them), so that thinning does not make a direction look unconstrained.
    degeneracy = FindDegeneracy(point_weight_ * h, params_.degenerate_info);
    out.min_info = degeneracy.min_info;
    if (degeneracy.free_translation) {
      out.ok = false;  // nothing in the scan pins the position
      return out;
    }
    Eigen::Vector3d step;
    if (degeneracy.degenerate) {
      // Gauss-Newton restricted to the constrained directions: no step along v.
      b = ConstrainedBasis(degeneracy);
      hr = b.transpose() * h * b + 1e-9 * Eigen::Matrix2d::Identity();
      step = -b * hr.ldlt().solve(b.transpose() * g);
    } else {
      step = -(h + 1e-9 * Eigen::Matrix3d::Identity()).ldlt().solve(g);
    }
    if (!step.allFinite()) return out;
    pose.x_m += step[0];
    pose.y_m += step[1];
    pose.yaw_rad = WrapAngle(pose.yaw_rad + step[2]);
    if (frac >= 1.0 && std::hypot(step[0], step[1]) < 1e-6 && std::abs(step[2]) < 1e-7) break;
  }
  const double sigma2 = std::max(sum_wr2 / std::max(1, used - 3), 1e-6);
  if (degeneracy.degenerate) {  // b and hr are the last step's, of this h
    const Eigen::Vector3d w(degeneracy.v.x(), degeneracy.v.y(), 0.0);
    out.covariance = sigma2 / point_weight_ * b * hr.inverse() * b.transpose() +
                     params_.degenerate_sigma_m * params_.degenerate_sigma_m * w * w.transpose();
    out.degenerate = true;
    out.degenerate_dx = degeneracy.v.x();
    out.degenerate_dy = degeneracy.v.y();
  } else {
    out.covariance = sigma2 / point_weight_ * (h + 1e-9 * Eigen::Matrix3d::Identity()).inverse();
  }
  out.rms_m = std::sqrt(sum_wr2 / std::max(1, used));
  out.pose = pose;
  out.ok = out.inliers >= std::max(10, static_cast<int>(0.3 * static_cast<double>(cur_n_)));
  return out;
}

MatchResult ScanMatcher::Match(const Pose2d& guess) {
  const MatchResult disks = MatchDisks(guess);
  const Pose2d start = disks.ok ? disks.pose : guess;
  MatchResult refined = Refine(start);
  if (refined.degenerate) {
    // Along the direction the scans do not constrain (a corridor's axis), the disks slid as
    // freely as the refinement would: take the guess's position along it and refine again.
    Pose2d kept = start;
    const double along = refined.degenerate_dx * (guess.x_m - start.x_m) +
                         refined.degenerate_dy * (guess.y_m - start.y_m);
    kept.x_m += along * refined.degenerate_dx;
    kept.y_m += along * refined.degenerate_dy;
    refined = Refine(kept);
  }
  refined.disks_current = disks.disks_current;
  refined.disks_reference = disks.disks_reference;
  refined.disks_matched = disks.disks_matched;
  return refined;
}

Eigen::Matrix3d CovarianceInParentFrame(const Eigen::Matrix3d& covariance,
                                        double reference_yaw_rad) {
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  const double c = std::cos(reference_yaw_rad), s = std::sin(reference_yaw_rad);
  rot(0, 0) = c;
  rot(0, 1) = -s;
  rot(1, 0) = s;
  rot(1, 1) = c;
  return rot * covariance * rot.transpose();
}

}  // namespace toponav::algorithms
