#include "algorithms/navigation/route_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/geometry/grid_traversal.h"

namespace toponav::algorithms {

namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr float kSqrt2 = 1.41421356f;

// The cell offsets whose centres lie within radius_m of a cell's centre.
std::vector<std::pair<int8_t, int8_t>> DiskOffsets(double radius_m, double cell_m) {
  std::vector<std::pair<int8_t, int8_t>> out;
  const int r = std::min(120, static_cast<int>(std::floor(radius_m / cell_m)));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      if (std::hypot(dx, dy) * cell_m <= radius_m + 1e-9) {
        out.emplace_back(static_cast<int8_t>(dx), static_cast<int8_t>(dy));
      }
    }
  }
  return out;
}

}  // namespace

RouteGrid::RouteGrid(const RouteGridParams& params, double centre_x_m, double centre_y_m)
    : params_(params),
      n_(std::max(8, static_cast<int>(std::ceil(params.size_m / params.cell_m)))),
      origin_x_m_(centre_x_m - 0.5 * n_ * params.cell_m),
      origin_y_m_(centre_y_m - 0.5 * n_ * params.cell_m) {
  const size_t cells = static_cast<size_t>(n_) * n_;
  evidence_.assign(cells, 0);
  seen_.assign(cells, 0);
  blocks_.assign(cells, 0);
  near_.assign(cells, 0);
  block_disk_ = DiskOffsets(params.block_radius_m, params.cell_m);
  cost_disk_ = DiskOffsets(params.cost_radius_m, params.cell_m);
  g_.assign(cells, 0.0f);
  f_.assign(cells, 0.0);
  parent_.assign(cells, -1);
  touched_.reserve(cells);
  heap_.Reset(cells, f_.data());
  heap_.Reserve(cells);
  cells_.reserve(cells);
  route_.resize(std::max<size_t>(2, params.max_points));
}

int RouteGrid::CellX(double x_m) const {
  return static_cast<int>(std::floor((x_m - origin_x_m_) / params_.cell_m));
}
int RouteGrid::CellY(double y_m) const {
  return static_cast<int>(std::floor((y_m - origin_y_m_) / params_.cell_m));
}

void RouteGrid::Stamp(int cx, int cy, int sign) {
  const auto add = [sign](uint16_t& count) { count = static_cast<uint16_t>(count + sign); };
  for (const auto& [dx, dy] : block_disk_) {
    if (InBounds(cx + dx, cy + dy)) add(blocks_[Index(cx + dx, cy + dy)]);
  }
  for (const auto& [dx, dy] : cost_disk_) {
    if (InBounds(cx + dx, cy + dy)) add(near_[Index(cx + dx, cy + dy)]);
  }
}

void RouteGrid::AddEvidence(int cx, int cy, int delta) {
  if (!InBounds(cx, cy)) return;
  const size_t i = Index(cx, cy);
  seen_[i] = 1;
  const bool was = evidence_[i] >= kOccupied;
  evidence_[i] = static_cast<uint8_t>(std::clamp<int>(evidence_[i] + delta, 0, kMaxEvidence));
  const bool is = evidence_[i] >= kOccupied;
  if (was != is) Stamp(cx, cy, is ? 1 : -1);
}

void RouteGrid::AddScan(const Pose2d& robot, std::span<const float> xs, std::span<const float> ys) {
  const double c = std::cos(robot.yaw_rad), s = std::sin(robot.yaw_rad);
  const size_t n = std::min(xs.size(), ys.size());
  for (size_t k = 0; k < n; ++k) {
    const double wx = robot.x_m + c * xs[k] - s * ys[k];
    const double wy = robot.y_m + s * xs[k] + c * ys[k];
    // Clear up to 1.5 cells short of the hit: a beam that grazes a wall crosses the wall's
    // cells next to its own end, and would wear them away.
    const double range = std::hypot(wx - robot.x_m, wy - robot.y_m);
    const double keep = range > 0.0 ? std::max(0.0, 1.0 - 1.5 * params_.cell_m / range) : 0.0;
    const double cx_m = robot.x_m + keep * (wx - robot.x_m);
    const double cy_m = robot.y_m + keep * (wy - robot.y_m);
    ForEachCellBefore(robot.x_m, robot.y_m, cx_m, cy_m, origin_x_m_, origin_y_m_, params_.cell_m,
                      4 * n_, [&](int cx, int cy) {
                        if (!InBounds(cx, cy)) return false;
                        AddEvidence(cx, cy, -1);
                        return true;
                      });
    AddEvidence(CellX(wx), CellY(wy), kHit);
  }
}

bool RouteGrid::Passable(int cx, int cy) const {
  if (!InBounds(cx, cy) || Occupied(cx, cy)) return false;
  if (blocks_[Index(cx, cy)] == 0) return true;
  const double escape_cells = params_.start_escape_m / params_.cell_m;
  return std::hypot(cx - start_cx_, cy - start_cy_) <= escape_cells;
}

float RouteGrid::Heuristic(int cx, int cy) const {
  const int dx = std::abs(cx - goal_cx_), dy = std::abs(cy - goal_cy_);
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  return static_cast<float>(params_.cell_m) *
         ((kSqrt2 - 1.0f) * static_cast<float>(lo) + static_cast<float>(hi));
}

void RouteGrid::Search(const Pose2d& start, const Pose2d& goal) {
  start_ = start;
  goal_ = goal;
  start_cx_ = CellX(start.x_m);
  start_cy_ = CellY(start.y_m);
  goal_cx_ = CellX(goal.x_m);
  goal_cy_ = CellY(goal.y_m);
  heap_.Forget(touched_);
  touched_.clear();
  expansions_ = 0;
  if (!InBounds(start_cx_, start_cy_) || !InBounds(goal_cx_, goal_cy_)) {
    state_ = RouteSearch::kUnreachable;
    return;
  }
  const auto start_cell = static_cast<int32_t>(Index(start_cx_, start_cy_));
  g_[start_cell] = 0.0f;
  parent_[start_cell] = -1;
  f_[start_cell] = Heuristic(start_cx_, start_cy_);
  touched_.push_back(start_cell);
  heap_.Update(start_cell);
  state_ = RouteSearch::kSearching;
}

RouteSearch RouteGrid::Step() {
  if (state_ != RouteSearch::kSearching) return state_;
  const float cell = static_cast<float>(params_.cell_m);
  const double tolerance_cells = params_.goal_tolerance_m / params_.cell_m;
  for (int e = 0; e < params_.max_expansions; ++e) {
    if (heap_.empty()) {
      state_ = RouteSearch::kUnreachable;
      last_expansions_ = expansions_;
      return state_;
    }
    const int32_t at = heap_.Pop();
    ++expansions_;
    const int x = at % n_, y = at / n_;
    if (std::hypot(x - goal_cx_, y - goal_cy_) <= tolerance_cells) {
      ExtractRoute(at);
      state_ = RouteSearch::kFound;
      last_expansions_ = expansions_;
      return state_;
    }
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (!Passable(nx, ny)) continue;
      if (k >= 4 && (!Passable(x + kDx[k], y) || !Passable(x, y + kDy[k]))) continue;
      const auto next = static_cast<int32_t>(Index(nx, ny));
      const bool fresh = !heap_.Seen(next);
      if (heap_.Settled(next)) continue;  // closed (the heuristic is consistent)
      const float near =
          std::min(1.0f, static_cast<float>(near_[next]) / static_cast<float>(kNearFull));
      const float step =
          (k < 4 ? cell : cell * kSqrt2) * (1.0f + static_cast<float>(params_.cost_scale) * near);
      const float g = g_[at] + step;
      if (!fresh && g >= g_[next]) continue;
      if (fresh) touched_.push_back(next);
      g_[next] = g;
      parent_[next] = at;
      f_[next] = g + Heuristic(nx, ny);
      heap_.Update(next);
    }
  }
  return state_;
}

void RouteGrid::ExtractRoute(int32_t end_cell) {
  cells_.clear();
  for (int32_t c = end_cell; c >= 0 && cells_.size() < cells_.capacity(); c = parent_[c]) {
    cells_.push_back(c);
  }
  // cells_ runs goal to start: walk it backwards, one point every point_spacing_m.
  route_len_ = 0;
  const size_t cap = route_.size();
  double since_m = 0.0;
  double px = start_.x_m, py = start_.y_m;
  for (size_t k = cells_.size(); k-- > 1 && route_len_ + 1 < cap;) {
    const double x = CentreX(cells_[k - 1] % n_), y = CentreY(cells_[k - 1] / n_);
    since_m += std::hypot(x - px, y - py);
    px = x;
    py = y;
    if (since_m >= params_.point_spacing_m && k > 1) {
      route_[route_len_++] = {x, y, 0.0};
      since_m = 0.0;
    }
  }
  route_[route_len_++] = goal_;
  for (size_t k = 0; k + 1 < route_len_; ++k) {
    route_[k].yaw_rad =
        std::atan2(route_[k + 1].y_m - route_[k].y_m, route_[k + 1].x_m - route_[k].x_m);
  }
}

}  // namespace toponav::algorithms
