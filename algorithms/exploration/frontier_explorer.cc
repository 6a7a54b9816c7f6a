#include "algorithms/exploration/frontier_explorer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {
namespace {

constexpr size_t kMaxGoals = 4096;
constexpr double kNavLatencyS = 0.5;  // as in vantage_explorer.cc
constexpr int kBlacklistCells = 5;    // explore_lite's goalOnBlacklist tolerance

}  // namespace

FrontierExplorer::FrontierExplorer(const FrontierParams& params, const Pose2d& start)
    : params_(params),
      grid_(params.grid_side_m, params.cell_m, start.x_m, start.y_m, params.bubble),
      visited_(static_cast<size_t>(grid_.width()) * static_cast<size_t>(grid_.width()), 0),
      in_frontier_(visited_.size(), 0) {
  queue_.reserve(visited_.size());
  frontier_queue_.reserve(visited_.size());
  frontiers_.reserve(params_.max_frontiers);
  blacklist_.reserve(params_.max_blacklist);
  goals_.reserve(kMaxGoals);
}

bool FrontierExplorer::NewFrontierCell(size_t index) const {
  if (grid_.state(index) != CellState::kUnknown || in_frontier_[index]) return false;
  const int w = grid_.width();
  const int cx = static_cast<int>(index % static_cast<size_t>(w));
  const int cy = static_cast<int>(index / static_cast<size_t>(w));
  constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int nx = cx + kDx[k], ny = cy + kDy[k];
    if (grid_.InBounds(nx, ny) && grid_.state(nx, ny) == CellState::kFree) return true;
  }
  return false;
}

void FrontierExplorer::BuildFrontier(size_t seed, const Pose2d& robot) {
  const int w = grid_.width();
  Frontier f;
  f.min_distance_m = 1e18;
  frontier_queue_.clear();
  frontier_queue_.push_back(static_cast<uint32_t>(seed));
  in_frontier_[seed] = 1;
  for (size_t head = 0; head < frontier_queue_.size(); ++head) {
    const size_t i = frontier_queue_[head];
    const int cx = static_cast<int>(i % static_cast<size_t>(w));
    const int cy = static_cast<int>(i / static_cast<size_t>(w));
    const double x = grid_.CentreX(cx), y = grid_.CentreY(cy);
    ++f.size;
    f.centroid_x_m += x;
    f.centroid_y_m += y;
    f.min_distance_m = std::min(f.min_distance_m, std::hypot(x - robot.x_m, y - robot.y_m));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = cx + dx, ny = cy + dy;
        if ((dx == 0 && dy == 0) || !grid_.InBounds(nx, ny)) continue;
        const size_t n = static_cast<size_t>(ny) * static_cast<size_t>(w) + static_cast<size_t>(nx);
        if (NewFrontierCell(n)) {
          in_frontier_[n] = 1;
          frontier_queue_.push_back(static_cast<uint32_t>(n));
        }
      }
    }
  }
  f.centroid_x_m /= f.size;
  f.centroid_y_m /= f.size;
  if (f.size * params_.cell_m < params_.min_frontier_size_m) return;
  const double distance_scale = params_.source_scaling ? params_.cell_m : 1.0;
  f.cost = params_.potential_scale * f.min_distance_m * distance_scale -
           params_.gain_scale * f.size * params_.cell_m;
  if (frontiers_.size() < frontiers_.capacity()) frontiers_.push_back(f);
}

void FrontierExplorer::Search(const Pose2d& robot) {
  frontiers_.clear();
  std::fill(visited_.begin(), visited_.end(), 0);
  std::fill(in_frontier_.begin(), in_frontier_.end(), 0);
  const int w = grid_.width();
  int sx = grid_.CellX(robot.x_m), sy = grid_.CellY(robot.y_m);
  if (!grid_.InBounds(sx, sy)) return;
  // The nearest free cell to the robot (nearestCell), within 1 m.
  if (grid_.state(sx, sy) != CellState::kFree) {
    const int r_max = static_cast<int>(1.0 / params_.cell_m);
    bool found = false;
    for (int r = 1; r <= r_max && !found; ++r) {
      for (int dy = -r; dy <= r && !found; ++dy) {
        for (int dx = -r; dx <= r && !found; ++dx) {
          if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
          if (grid_.InBounds(sx + dx, sy + dy) &&
              grid_.state(sx + dx, sy + dy) == CellState::kFree) {
            sx += dx;
            sy += dy;
            found = true;
          }
        }
      }
    }
    if (!found) return;
  }
  queue_.clear();
  const size_t start = static_cast<size_t>(sy) * static_cast<size_t>(w) + static_cast<size_t>(sx);
  queue_.push_back(static_cast<uint32_t>(start));
  visited_[start] = 1;
  constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
  for (size_t head = 0; head < queue_.size(); ++head) {
    const size_t i = queue_[head];
    const int cx = static_cast<int>(i % static_cast<size_t>(w));
    const int cy = static_cast<int>(i / static_cast<size_t>(w));
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (!grid_.InBounds(nx, ny)) continue;
      const size_t n = static_cast<size_t>(ny) * static_cast<size_t>(w) + static_cast<size_t>(nx);
      if (grid_.state(n) == CellState::kFree && !visited_[n]) {
        visited_[n] = 1;
        queue_.push_back(static_cast<uint32_t>(n));
      } else if (NewFrontierCell(n)) {
        BuildFrontier(n, robot);
      }
    }
  }
  std::sort(frontiers_.begin(), frontiers_.end(),
            [](const Frontier& a, const Frontier& b) { return a.cost < b.cost; });
}

bool FrontierExplorer::Blacklisted(double x_m, double y_m) const {
  const double tolerance = kBlacklistCells * params_.cell_m;
  for (const Pose2d& b : blacklist_) {
    if (std::abs(b.x_m - x_m) <= tolerance && std::abs(b.y_m - y_m) <= tolerance) return true;
  }
  return false;
}

void FrontierExplorer::Plan(const ExploreInput& in, ExploreOutput* out) {
  last_plan_s_ = in.now_s;
  Search(in.pose);
  const Frontier* target = nullptr;
  for (const Frontier& f : frontiers_) {
    if (!Blacklisted(f.centroid_x_m, f.centroid_y_m)) {
      target = &f;
      break;
    }
  }
  if (target == nullptr) {
    state_ = ExploreState::kFinished;
    end_ = ExploreEnd::kCovered;
    out->publish = true;
    out->has_goal = false;
    return;
  }
  const bool same_goal =
      has_goal_ && goal_.x_m == target->centroid_x_m && goal_.y_m == target->centroid_y_m;
  if (!same_goal || prev_distance_m_ > target->min_distance_m) {
    last_progress_s_ = in.now_s;
    prev_distance_m_ = target->min_distance_m;
  }
  if (in.now_s - last_progress_s_ > params_.progress_timeout_s) {
    if (blacklist_.size() >= blacklist_.capacity()) {
      state_ = ExploreState::kFinished;
      end_ = ExploreEnd::kCapacity;
      out->publish = true;
      out->has_goal = false;
      return;
    }
    blacklist_.push_back({target->centroid_x_m, target->centroid_y_m, 0.0});
    has_goal_ = false;
    return Plan(in, out);  // at most once per blacklisted goal: the list only grows
  }
  if (same_goal) return;
  has_goal_ = true;
  goal_ = {target->centroid_x_m, target->centroid_y_m, std::numeric_limits<double>::quiet_NaN()};
  goal_sent_s_ = in.now_s;
  last_gain_s_ = in.now_s;
  awaiting_end_ = true;
  if (goals_.size() < goals_.capacity()) goals_.push_back(goal_);
  out->publish = true;
  out->has_goal = true;
  out->goal = goal_;
}

ExploreOutput FrontierExplorer::Step(const ExploreInput& in) {
  ExploreOutput out;
  if (state_ == ExploreState::kFinished) return out;
  if (in.scan_new) grid_.Integrate(in.pose, in.xs, in.ys);
  if (last_plan_s_ < -1e8) last_gain_s_ = in.now_s;
  if (in.now_s - last_gain_s_ > params_.no_progress_s) {
    state_ = ExploreState::kFinished;
    end_ = ExploreEnd::kTimeout;
    out.publish = true;
    return out;
  }
  const bool ended = awaiting_end_ && in.nav_ended && in.now_s - goal_sent_s_ > kNavLatencyS;
  if (ended) {
    // reachedGoal: an aborted goal is blacklisted (and forgotten); either way a new plan at once.
    // A goal reached whose frontier is still there stays the goal (same_goal), and the progress
    // timeout blacklists it, as in the source.
    awaiting_end_ = false;
    const double d = std::hypot(in.pose.x_m - goal_.x_m, in.pose.y_m - goal_.y_m);
    if (d > 0.5 && blacklist_.size() < blacklist_.capacity()) {
      blacklist_.push_back(goal_);
      has_goal_ = false;
    }
    Plan(in, &out);
  } else if (in.now_s - last_plan_s_ >= params_.planner_period_s) {
    Plan(in, &out);
  }
  return out;
}

}  // namespace toponav::algorithms
