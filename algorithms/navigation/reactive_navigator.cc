#include "algorithms/navigation/reactive_navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {

namespace {

double Dist(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

// (x, y) in the frame of `frame` (both odom).
void ToFrame(const Pose2d& frame, double x_m, double y_m, double* bx, double* by) {
  const double c = std::cos(frame.yaw_rad), s = std::sin(frame.yaw_rad);
  const double dx = x_m - frame.x_m, dy = y_m - frame.y_m;
  *bx = c * dx + s * dy;
  *by = -s * dx + c * dy;
}

}  // namespace

NavCommand PotentialControl(double alpha_rad, double alpha_nu_rad, double dist_to_goal_m,
                            const ReactiveParams& params) {
  NavCommand cmd;
  cmd.state = NavState::kDriving;
  const double delta = WrapAngle(alpha_nu_rad - alpha_rad);
  const double slow = std::min(1.0, dist_to_goal_m / params.slow_radius_m);
  cmd.v_mps = params.v_max_mps * slow * std::max(0.0, std::cos(delta));
  cmd.omega_radps = std::abs(delta) <= M_PI / 2 ? params.omega_max_radps * std::sin(delta)
                                                : std::copysign(params.omega_max_radps, delta);
  return cmd;
}

ReactiveNavigator::ReactiveNavigator(const ReactiveParams& params)
    : params_(params),
      memory_(params.max_disks, params.memory_horizon_s),
      scan_disks_(params.max_disks),
      guide_(params.max_guide_points) {
  wave_n_ =
      std::max(8, static_cast<int>(std::lround(params.escape_window_m / params.escape_cell_m)));
  const size_t cells = static_cast<size_t>(wave_n_) * wave_n_;
  wave_blocked_.assign(cells, 0);
  wave_cost_.assign(cells, 0.0f);
  wave_heap_.reserve(8 * cells);
}

void ReactiveNavigator::SetGoal(const Pose2d& goal, bool any_heading) {
  goal_ = goal;
  has_goal_ = true;
  arrival_.Reset(any_heading);
  escaping_ = false;
  waypoint_ = goal;
  guide_.Clear();
}

void ReactiveNavigator::SetGuide(std::span<const Pose2d> route) { guide_.Set(route); }

size_t ReactiveNavigator::NearVisibleGuidePoint(size_t nearest) const {
  // No route point is both visible and accessible (a gap the disks' margins close but the
  // guide's grid keeps open): the furthest visible one within guide_near_m along the route,
  // and the potential's repulsion keeps the robot off the disks on the way.
  size_t chosen = guide_.size();
  double along = 0.0;
  for (size_t k = nearest; k < guide_.size() && along <= params_.guide_near_m; ++k) {
    if (k > nearest) {
      along += Dist(guide_[k].x_m, guide_[k].y_m, guide_[k - 1].x_m, guide_[k - 1].y_m);
    }
    if (Visible(guide_[k].x_m, guide_[k].y_m)) chosen = k;
  }
  return chosen;
}

bool ReactiveNavigator::GuideWaypoint(const Pose2d& robot) {
  if (guide_.empty()) return false;
  const size_t nearest = guide_.Nearest(robot.x_m, robot.y_m);
  // Forward from the nearest point: the last one seen and reachable before the first that is
  // not (once one was found).
  size_t chosen = guide_.size();
  for (size_t k = nearest; k < guide_.size(); ++k) {
    const Pose2d& p = guide_[k];
    if (Visible(p.x_m, p.y_m) && Accessible(robot, p.x_m, p.y_m)) {
      chosen = k;
    } else if (chosen < guide_.size()) {
      break;
    }
  }
  if (chosen == guide_.size()) chosen = NearVisibleGuidePoint(nearest);
  if (chosen == guide_.size()) return false;
  const Pose2d& p = guide_[chosen];
  if (chosen + 1 < guide_.size() && Dist(p.x_m, p.y_m, robot.x_m, robot.y_m) < 0.2) return false;
  waypoint_ = chosen + 1 == guide_.size() ? goal_ : p;
  return true;
}

void ReactiveNavigator::OnScan(const Pose2d& robot, std::span<const float> xs,
                               std::span<const float> ys, std::span<const size_t> breaks,
                               int64_t now_ns) {
  const size_t n = CoverWithDisks(xs, ys, breaks, params_.covering, now_ns, scan_disks_);
  polar_.Build(xs, ys);
  has_scan_ = true;
  scan_pose_ = robot;
  memory_.Update(robot, {scan_disks_.data(), n}, polar_, now_ns);
}

bool ReactiveNavigator::Visible(double px_m, double py_m) const {
  if (!has_scan_) return false;  // an empty scan (open space) sees everything
  double bx, by;
  ToFrame(scan_pose_, px_m, py_m, &bx, &by);
  return polar_.Visible(bx, by, 0.0);  // eq. 2.7: the ray itself; eq. 2.8 checks the body
}

bool ReactiveNavigator::Accessible(const Pose2d& robot, double px_m, double py_m) const {
  const double ux = px_m - robot.x_m, uy = py_m - robot.y_m;
  const double len = std::hypot(ux, uy);
  // The robot's disk with the margin delta_p, at p and all along the way there.
  const double clearance = params_.potential.robot_radius_m + params_.delta_p_m;
  for (const Disk& o : memory_.disks()) {
    const double sx = o.x_m - px_m, sy = o.y_m - py_m, sr = clearance + o.r_m;
    if (sx * sx + sy * sy < sr * sr) return false;  // cannot stand at p
    if (len < 1e-6) continue;
    const double ox = o.x_m - robot.x_m, oy = o.y_m - robot.y_m;
    const double t = (ox * ux + oy * uy) / len;
    if (t <= 0.0 || t >= len) continue;
    const double perp = std::abs(ox * uy - oy * ux) / len;
    if (perp - o.r_m < clearance) return false;
  }
  return true;
}

double ReactiveNavigator::VisitedCount(double x_m, double y_m) const {
  double n = 0.0;
  for (size_t k = 0; k < visited_count_; ++k) {
    const double dx = visited_[k].x_m - x_m, dy = visited_[k].y_m - y_m;
    if (dx * dx + dy * dy < params_.visited_radius_m * params_.visited_radius_m) n += 1.0;
  }
  return n;
}

void ReactiveNavigator::Remember(const Pose2d& robot, int64_t now_ns) {
  if (visited_count_ > 0 && now_ns - last_visit_ns_ < 1'000'000'000) return;
  last_visit_ns_ = now_ns;
  visited_[visited_head_] = robot;
  visited_head_ = (visited_head_ + 1) % kVisited;
  visited_count_ = std::min(kVisited, visited_count_ + 1);
}

void ReactiveNavigator::MarkBlockedCells(double x0, double y0) {
  // The wavefront's window: n x n cells of escape_cell_m from (x0, y0); a cell is blocked when
  // its centre is within a remembered disk grown by the robot's radius and margin.
  const int n = wave_n_;
  const double cell = params_.escape_cell_m;
  const auto cell_of = [&](double x, double y, int* cx, int* cy) {
    *cx = static_cast<int>(std::floor((x - x0) / cell));
    *cy = static_cast<int>(std::floor((y - y0) / cell));
  };
  std::fill(wave_blocked_.begin(), wave_blocked_.end(), 0);
  const double grow = params_.potential.robot_radius_m + params_.potential.margin_m;
  for (const Disk& o : memory_.disks()) {
    const double r = o.r_m + grow;
    int ax, ay, bx, by;
    cell_of(o.x_m - r, o.y_m - r, &ax, &ay);
    cell_of(o.x_m + r, o.y_m + r, &bx, &by);
    for (int cy = std::max(0, ay); cy <= std::min(n - 1, by); ++cy) {
      for (int cx = std::max(0, ax); cx <= std::min(n - 1, bx); ++cx) {
        const double dx = x0 + (cx + 0.5) * cell - o.x_m, dy = y0 + (cy + 0.5) * cell - o.y_m;
        if (dx * dx + dy * dy < r * r) wave_blocked_[static_cast<size_t>(cy) * n + cx] = 1;
      }
    }
  }
}

bool ReactiveNavigator::WavefrontWaypoint(const Pose2d& robot) {
  const int n = wave_n_;
  const double cell = params_.escape_cell_m;
  const double x0 = robot.x_m - 0.5 * n * cell, y0 = robot.y_m - 0.5 * n * cell;
  const auto cell_of = [&](double x, double y, int* cx, int* cy) {
    *cx = static_cast<int>(std::floor((x - x0) / cell));
    *cy = static_cast<int>(std::floor((y - y0) / cell));
    return *cx >= 0 && *cy >= 0 && *cx < n && *cy < n;
  };
  MarkBlockedCells(x0, y0);
  // The goal, or the window's edge point nearest to it when it lies outside.
  const double half = 0.5 * n * cell - 0.5 * cell;
  const double gx = std::clamp(goal_.x_m, robot.x_m - half, robot.x_m + half);
  const double gy = std::clamp(goal_.y_m, robot.y_m - half, robot.y_m + half);
  int gcx, gcy, rcx, rcy;
  if (!cell_of(gx, gy, &gcx, &gcy) || !cell_of(robot.x_m, robot.y_m, &rcx, &rcy)) return false;
  // Dijkstra from the goal over free cells (8-connected), until the robot's cell is settled: the
  // descent below only steps to cells cheaper than the robot's, all settled by then (a cell
  // still queued costs at least as much), so it is the descent of the whole wavefront.
  std::fill(wave_cost_.begin(), wave_cost_.end(), std::numeric_limits<float>::infinity());
  wave_heap_.clear();
  const int32_t goal_idx = gcy * n + gcx;
  const int32_t robot_idx = rcy * n + rcx;
  wave_cost_[goal_idx] = 0.0f;
  wave_heap_.emplace_back(0.0f, goal_idx);
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static constexpr float kLen[8] = {1, 1, 1, 1, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};
  while (!wave_heap_.empty()) {
    std::pop_heap(wave_heap_.begin(), wave_heap_.end(), std::greater<>());
    const auto [c, idx] = wave_heap_.back();
    wave_heap_.pop_back();
    if (c > wave_cost_[idx]) continue;
    if (idx == robot_idx) break;
    const int x = idx % n, y = idx / n;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
      const int32_t nidx = ny * n + nx;
      if (wave_blocked_[nidx] && nidx != robot_idx) continue;
      const float nc = c + kLen[k];
      if (nc >= wave_cost_[nidx]) continue;
      if (wave_heap_.size() == wave_heap_.capacity()) return false;
      wave_cost_[nidx] = nc;
      wave_heap_.emplace_back(nc, nidx);
      std::push_heap(wave_heap_.begin(), wave_heap_.end(), std::greater<>());
    }
  }
  int32_t at = robot_idx;
  if (!std::isfinite(wave_cost_[at])) return false;
  // Descend the wavefront; keep the furthest point that is visible and accessible.
  bool found = false;
  for (int guard = 0; guard < 4 * n && wave_cost_[at] > 0.0f; ++guard) {
    const int x = at % n, y = at / n;
    int32_t next = at;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
      if (wave_cost_[ny * n + nx] < wave_cost_[next]) next = ny * n + nx;
    }
    if (next == at) break;
    const double px = x0 + (next % n + 0.5) * cell, py = y0 + (next / n + 0.5) * cell;
    if (!(Visible(px, py) && Accessible(robot, px, py))) {
      if (found) break;
    } else if (Dist(px, py, robot.x_m, robot.y_m) > 0.15) {
      waypoint_ = {px, py, std::atan2(py - robot.y_m, px - robot.x_m)};
      found = true;
    }
    at = next;
  }
  return found;
}

void ReactiveNavigator::UpdateWaypoint(const Pose2d& robot) {
  waypoint_is_goal_ = false;
  guided_ = false;
  if (escaping_) {
    // Keep the escape waypoint until it is reached or the goal comes into reach.
    if (Dist(robot.x_m, robot.y_m, waypoint_.x_m, waypoint_.y_m) > 0.25 &&
        !(Visible(goal_.x_m, goal_.y_m) && Accessible(robot, goal_.x_m, goal_.y_m))) {
      return;
    }
    escaping_ = false;
  }
  if (Visible(goal_.x_m, goal_.y_m) && Accessible(robot, goal_.x_m, goal_.y_m)) {
    waypoint_ = goal_;
    waypoint_is_goal_ = true;
    escaping_ = false;
    return;
  }
  if (GuideWaypoint(robot)) {
    guided_ = true;
    escaping_ = false;
    return;
  }
  // Imagine the motion towards g over the known disks.
  const std::span<const Disk> disks = memory_.disks();
  Pose2d pose = robot;
  Pose2d last_ok = robot;
  bool boundary_found = false;
  const double d0 = Dist(robot.x_m, robot.y_m, goal_.x_m, goal_.y_m);
  double best_d = d0;
  for (int i = 0; i < params_.imagine_steps; ++i) {
    const double dg = Dist(pose.x_m, pose.y_m, goal_.x_m, goal_.y_m);
    if (dg < params_.arrival.tau_c_m) break;
    const GradientResult g =
        NegativeGradientBearing(pose.x_m, pose.y_m, goal_, disks, params_.potential);
    const NavCommand cmd = PotentialControl(pose.yaw_rad, g.bearing_rad, dg, params_);
    const double dt = params_.imagine_dt_s;
    pose.x_m += cmd.v_mps * std::cos(pose.yaw_rad) * dt;
    pose.y_m += cmd.v_mps * std::sin(pose.yaw_rad) * dt;
    pose.yaw_rad = WrapAngle(pose.yaw_rad + cmd.omega_radps * dt);
    best_d = std::min(best_d, Dist(pose.x_m, pose.y_m, goal_.x_m, goal_.y_m));
    if (!boundary_found) {
      if (Visible(pose.x_m, pose.y_m) && Accessible(robot, pose.x_m, pose.y_m)) {
        last_ok = pose;
      } else {
        boundary_found = true;
      }
    }
  }
  const bool stalled = best_d > d0 - 0.2 ||
                       Dist(robot.x_m, robot.y_m, last_ok.x_m, last_ok.y_m) < 0.2 ||
                       VisitedCount(robot.x_m, robot.y_m) >= params_.stall_visits;
  if (stalled && WavefrontWaypoint(robot)) {
    escaping_ = true;
    return;
  }
  waypoint_ = last_ok;
}

NavCommand ReactiveNavigator::Step(const Pose2d& robot, int64_t now_ns) {
  NavCommand cmd;
  if (!has_goal_) return cmd;
  Remember(robot, now_ns);
  if (arrival_.Step(robot, goal_, params_.arrival, params_.omega_max_radps, &cmd)) return cmd;
  const double dg = Dist(robot.x_m, robot.y_m, goal_.x_m, goal_.y_m);
  UpdateWaypoint(robot);
  const GradientResult g =
      NegativeGradientBearing(robot.x_m, robot.y_m, waypoint_, memory_.disks(), params_.potential);
  cmd = PotentialControl(robot.yaw_rad, g.bearing_rad, dg, params_);
  if (!waypoint_is_goal_) {
    // Towards an intermediate waypoint the speed follows the distance to it, not to g.
    const double dw = Dist(robot.x_m, robot.y_m, waypoint_.x_m, waypoint_.y_m);
    cmd = PotentialControl(robot.yaw_rad, g.bearing_rad, std::max(dw, params_.slow_radius_m),
                           params_);
  }
  if (g.blocked) cmd.state = NavState::kBlocked;
  return cmd;
}

}  // namespace toponav::algorithms
