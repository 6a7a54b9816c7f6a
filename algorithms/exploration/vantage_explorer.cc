#include "algorithms/exploration/vantage_explorer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace toponav::algorithms {
namespace {

constexpr size_t kMaxTakenPerBase = 32;
constexpr double kStillMps = 0.02;
constexpr double kStillRadps = 0.05;
// A move's end is believed only this long after its goal was handed over (nav's status of the
// previous goal may still be on its channel).
constexpr double kNavLatencyS = 0.5;
// Goals carry no heading: the lasers see all around (nav_types.h).
constexpr double kAnyHeading = std::numeric_limits<double>::quiet_NaN();

double Distance(const Pose2d& a, const Pose2d& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

}  // namespace

const char* ExploreEndName(ExploreEnd e) {
  switch (e) {
    case ExploreEnd::kNone:
      return "none";
    case ExploreEnd::kCovered:
      return "covered";
    case ExploreEnd::kNoDirection:
      return "no movement direction left";
    case ExploreEnd::kTimeout:
      return "no new vantage point before the timeout";
    case ExploreEnd::kCapacity:
      return "base-point memory full";
    case ExploreEnd::kFault:
      return "sensor fault";
    case ExploreEnd::kStalled:
      return "no coverage expected from further vantage points";
  }
  return "?";
}

VantageExplorer::VantageExplorer(const VantageParams& params)
    : params_(params),
      decider_(params.bubble, params.local),
      current_bubble_(params.bubble),
      moved_bubble_(params.bubble) {
  bases_.reserve(params_.max_bases);
  parents_.reserve(params_.max_bases);
  taken_.resize(params_.max_bases);
  for (auto& t : taken_) t.reserve(kMaxTakenPerBase);
  failed_returns_.assign(params_.max_bases, 0);
  unexplored_.reserve(params_.max_views);
  fresh_.reserve(2 * static_cast<size_t>(params_.bubble.bins) + 8);
  directions_.reserve(64);
  elsewhere_directions_.reserve(64);
  order_.reserve(params_.max_bases);
  // Every bubble a base point will hold, made now: base point k uses bubbles_[k].
  bubbles_.assign(params_.max_bases, LaserBubble(params_.bubble));
}

void VantageExplorer::AddBase(const Pose2d& pose, std::span<const float> xs,
                              std::span<const float> ys) {
  const uint32_t k = static_cast<uint32_t>(bases_.size());
  bases_.push_back(pose);
  parents_.push_back(current_);
  LaserBubble& bubble = bubbles_[k];
  bubble.Build(xs, ys);
  // V_k: earlier entries whose centre x_k now sees (eq. 3.5).
  const size_t before = unexplored_.size();
  unexplored_.erase(
      std::remove_if(unexplored_.begin(), unexplored_.end(),
                     [&](const ViewDirection& e) { return Visible(bubble, pose, e.cx_m, e.cy_m); }),
      unexplored_.end());
  explored_count_ += before - unexplored_.size();
  // Stall: base points in a row that explored nothing pending.
  stalled_bases_ = before == unexplored_.size() ? stalled_bases_ + 1 : 0;
  // O_k and O_k^inf, less what an earlier base point has seen.
  fresh_.clear();
  ExtractViews(bubble, pose, k, params_.views, &fresh_);
  for (const ViewDirection& e : fresh_) {
    bool seen = false;
    for (size_t j = 0; j < k && !seen; ++j) {
      if (Distance(bases_[j], pose) > 2.0 * params_.bubble.max_range_m) continue;
      seen = Visible(bubbles_[j], bases_[j], e.cx_m, e.cy_m);
    }
    if (seen) {
      ++explored_count_;
    } else if (unexplored_.size() < unexplored_.capacity()) {
      unexplored_.push_back(e);
    }
  }
  current_ = static_cast<int32_t>(k);
}

void VantageExplorer::Finish(ExploreEnd end, ExploreOutput* out) {
  state_ = ExploreState::kFinished;
  end_ = end;
  out->publish = true;
  out->has_goal = false;
}

void VantageExplorer::Decide(const Pose2d& robot, double now_s, ExploreOutput* out) {
  // An entry that max_attempts moves were chosen for and that is still unexplored is given up
  // (a sliver behind a wall, a gap the robot cannot reach): counted, not chased for ever.
  const size_t before = unexplored_.size();
  unexplored_.erase(
      std::remove_if(unexplored_.begin(), unexplored_.end(),
                     [&](const ViewDirection& e) { return e.attempts >= params_.max_attempts; }),
      unexplored_.end());
  given_up_ += before - unexplored_.size();
  if (unexplored_.empty()) return Finish(ExploreEnd::kCovered, out);
  if (DecideHere(robot, now_s, DecisionPass::kFull, out)) return;
  // No movement direction here: back-trace. The thesis goes back to x_{k-1}; we go back to the
  // nearest base point that still has a movement direction (x_{k-1} first), rather than walking
  // the whole chain back one base point at a time. The search spreads over Steps.
  StartSearch(robot, DecisionPass::kFull);
  out->has_goal = false;  // hold still while searching
}

bool VantageExplorer::DecideHere(const Pose2d& robot, double now_s, DecisionPass pass,
                                 ExploreOutput* out) {
  const size_t k = static_cast<size_t>(current_);
  decider_.Decide(bubbles_[k], bases_[k], static_cast<uint32_t>(k), unexplored_, bases_, taken_[k],
                  &directions_, pass);
  state_since_s_ = now_s;
  out->publish = true;
  return MoveAlongBest(robot, out);
}

bool VantageExplorer::MoveAlongBest(const Pose2d& robot, ExploreOutput* out) {
  const size_t k = static_cast<size_t>(current_);
  std::vector<double>& taken = taken_[k];
  if (directions_.empty() || taken.size() >= taken.capacity()) return false;
  const MoveDirection& best = directions_.front();  // A* = argmax xi (section 3.6)
  taken.push_back(best.bearing_rad);
  decider_.CountAttempts(bubbles_[k], bases_[k], best.bearing_rad, unexplored_);
  move_bearing_rad_ = best.bearing_rad;
  move_start_ = robot;
  // Along u(A*) to goal_margin short of the depth there (the move ends earlier at a vantage
  // point, section 3.6).
  const double length = std::min(std::max(best.free_m - params_.goal_margin_m, params_.min_move_m),
                                 params_.bubble.max_range_m);
  const Pose2d& b = bases_[k];
  out->has_goal = true;
  out->goal = {b.x_m + length * std::cos(best.bearing_rad),
               b.y_m + length * std::sin(best.bearing_rad), kAnyHeading};
  state_ = ExploreState::kMoving;
  return true;
}

void VantageExplorer::StartSearch(const Pose2d& robot, DecisionPass pass) {
  const int32_t except = current_;
  const int32_t parent = parents_[static_cast<size_t>(except)];
  order_.clear();
  for (size_t j = 0; j < bases_.size(); ++j) {
    if (static_cast<int32_t>(j) == except) continue;
    // x_{k-1} first, then by distance.
    const double d = static_cast<int32_t>(j) == parent ? -1.0 : Distance(robot, bases_[j]);
    order_.push_back({d, static_cast<int32_t>(j)});
  }
  std::sort(order_.begin(), order_.end());
  search_next_ = 0;
  search_pass_ = pass;
  state_ = ExploreState::kSearching;
}

int32_t VantageExplorer::SearchStep() {
  for (int n = 0; n < params_.search_per_step && search_next_ < order_.size(); ++n) {
    const size_t b = static_cast<size_t>(order_[search_next_++].second);
    if (taken_[b].size() >= taken_[b].capacity()) continue;
    if (failed_returns_[b] >= params_.max_attempts) continue;
    if (decider_.Decide(bubbles_[b], bases_[b], static_cast<uint32_t>(b), unexplored_, bases_,
                        taken_[b], &elsewhere_directions_, search_pass_) > 0) {
      return static_cast<int32_t>(b);
    }
  }
  return -1;
}

void VantageExplorer::AfterSearch(int32_t found, const Pose2d& robot, double now_s,
                                  ExploreOutput* out) {
  if (found >= 0) return ReturnTo(found, now_s, out);
  // The next pass (beyond the thesis), here first: without the overlap test, which can exclude
  // the only way to what is left (a corridor opening beyond an earlier base point); then, at the
  // first base point only, also with a short first step (a start in a cluttered passage: later
  // base points were reached by a move, and what their full steps cannot reach is left, as the
  // short steps would chase slivers at the end of every exploration).
  const bool last = search_pass_ == DecisionPass::kShortStep ||
                    (search_pass_ == DecisionPass::kNoOverlap && bases_.size() > 1);
  if (last) return Finish(ExploreEnd::kNoDirection, out);
  const auto next = static_cast<DecisionPass>(static_cast<uint8_t>(search_pass_) + 1);
  if (DecideHere(robot, now_s, next, out)) return;
  StartSearch(robot, next);
}

void VantageExplorer::ReturnTo(int32_t base, double now_s, ExploreOutput* out) {
  target_ = base;
  const Pose2d& p = bases_[static_cast<size_t>(base)];
  state_since_s_ = now_s;
  out->publish = true;
  out->has_goal = true;
  out->goal = {p.x_m, p.y_m, kAnyHeading};
  state_ = ExploreState::kReturning;
}

bool VantageExplorer::IsVantagePoint(const ExploreInput& in) {
  const double since = in.now_s - state_since_s_;
  if (in.nav_ended && since > kNavLatencyS) return true;  // (b) blocked or at the end
  if (!in.scan_new) return false;
  const double travelled = Distance(in.pose, move_start_);
  if (travelled < params_.min_move_m) return false;
  const size_t k = static_cast<size_t>(current_);
  // (a) visual connectivity to x_k lost.
  if (!Visible(bubbles_[k], bases_[k], in.pose.x_m, in.pose.y_m)) return true;
  if (!SamePlace(in.pose)) return true;
  if (travelled < params_.local.tau_s_m) return false;
  // (c) no coverage expected from going on.
  if (current_bubble_.open(current_bubble_.BinOf(move_bearing_rad_ - in.pose.yaw_rad))) {
    return false;
  }
  const Pose2d ahead = decider_.StepFrom(in.pose, move_bearing_rad_);
  current_bubble_.TransformOptimistic(in.pose, ahead, &moved_bubble_);
  for (const ViewDirection& e : unexplored_) {
    if (!Visible(current_bubble_, in.pose, e.cx_m, e.cy_m) &&
        Visible(moved_bubble_, ahead, e.cx_m, e.cy_m)) {
      return false;
    }
  }
  return true;
}

ExploreOutput VantageExplorer::Step(const ExploreInput& in) {
  ExploreOutput out;
  if (!started_) {
    started_ = true;
    state_since_s_ = last_base_s_ = in.now_s;
  }
  if (state_ == ExploreState::kFinished) return out;
  if (in.now_s - last_base_s_ > params_.no_progress_s) {
    Finish(ExploreEnd::kTimeout, &out);
    return out;
  }
  if (in.scan_new && state_ == ExploreState::kMoving) current_bubble_.Build(in.xs, in.ys);
  switch (state_) {
    case ExploreState::kSettling: {
      const bool still = std::abs(in.v_mps) < kStillMps && std::abs(in.omega_radps) < kStillRadps;
      if (!still || !in.scan_new || in.now_s - state_since_s_ < params_.settle_s) break;
      const bool moved_away =
          current_ < 0 ||
          Distance(in.pose, bases_[static_cast<size_t>(current_)]) >= params_.min_move_m;
      if (moved_away) {
        if (bases_.size() >= params_.max_bases) {
          Finish(ExploreEnd::kCapacity, &out);
          break;
        }
        AddBase(in.pose, in.xs, in.ys);
        last_base_s_ = in.now_s;
        out.new_base = true;
        if (stalled_bases_ >= params_.stall_bases) {
          Finish(ExploreEnd::kStalled, &out);
          break;
        }
      }
      Decide(in.pose, in.now_s, &out);
      break;
    }
    case ExploreState::kMoving:
      if (IsVantagePoint(in)) {
        state_ = ExploreState::kSettling;
        state_since_s_ = in.now_s;
        out.publish = true;  // stop
      }
      break;
    case ExploreState::kReturning:
      if (in.nav_ended && in.now_s - state_since_s_ > kNavLatencyS) {
        const size_t t = static_cast<size_t>(target_);
        if (Distance(in.pose, bases_[t]) < params_.min_move_m) {
          current_ = target_;
          out.returned_to = target_;
          Decide(in.pose, in.now_s, &out);
        } else {
          // The navigator gave up on the way back: look around here instead.
          ++failed_returns_[t];
          state_ = ExploreState::kSettling;
          state_since_s_ = in.now_s;
          out.publish = true;
        }
      }
      break;
    case ExploreState::kSearching: {
      const int32_t found = SearchStep();
      if (found >= 0 || search_next_ >= order_.size()) AfterSearch(found, in.pose, in.now_s, &out);
      break;
    }
    case ExploreState::kFinished:
      break;
  }
  return out;
}

}  // namespace toponav::algorithms
