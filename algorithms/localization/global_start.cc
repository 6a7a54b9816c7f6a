#include "algorithms/localization/global_start.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace toponav::algorithms {
namespace {

ScanMatchParams GlobalMatchParams(const GlobalStartParams& p) {
  ScanMatchParams m;
  m.heading_window_rad = M_PI;  // the DFC heading only seeds the search: any heading
  m.match_start_m = p.match_start_m;
  return m;
}

}  // namespace

const char* ToString(GlobalStartState state) {
  switch (state) {
    case GlobalStartState::kIdle:
      return "idle";
    case GlobalStartState::kSearching:
      return "searching";
    case GlobalStartState::kLocated:
      return "located";
    case GlobalStartState::kAmbiguous:
      return "ambiguous";
    case GlobalStartState::kNotFound:
      return "not found";
  }
  return "?";
}

GlobalStart::GlobalStart(const ReferenceMap* map, const GlobalStartParams& params)
    : map_(map), params_(params), matcher_(GlobalMatchParams(params)) {
  const size_t n = map_ == nullptr ? 0 : map_->size();
  order_.resize(n);
  distance_.assign(n, 0.0);
  heading_.assign(n, 0.0);
  bin_range_.assign(kBins, 0.0);
  matches_.reserve(static_cast<size_t>(std::max(1, params_.max_candidates)) * kSeeds.size());
}

bool GlobalStart::Begin(std::span<const double> xs, std::span<const double> ys,
                        const Dfc* current_dfc, const AppearanceDescriptor* current) {
  result_ = GlobalStartResult{};
  matches_.clear();
  next_ = 0;
  reference_ok_ = false;
  const size_t n = order_.size();
  if (n == 0 || !matcher_.SetCurrent(xs, ys)) {
    result_.state = GlobalStartState::kNotFound;
    return false;
  }
  // The current scan's nearest return per bearing bin, for the free-space test.
  std::fill(bin_range_.begin(), bin_range_.end(), std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    const size_t b = Bin(xs[i], ys[i]);
    bin_range_[b] = std::min(bin_range_[b], std::hypot(xs[i], ys[i]));
  }
  std::iota(order_.begin(), order_.end(), 0);
  size_t count = n;
  result_.camera = current != nullptr && current_dfc != nullptr;
  if (result_.camera) {
    double wsum = 0.0, wx = 0.0, wy = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const ReferenceNode& node = (*map_)[i];
      distance_[i] = DescriptorDistance(node.descriptor, *current);
      heading_[i] = HeadingDifference(node.dfc, *current_dfc);
      const double w = 1.0 / ((distance_[i] + 1e-9) * (distance_[i] + 1e-9));
      wsum += w;
      wx += w * node.pose.x_m;
      wy += w * node.pose.y_m;
    }
    result_.interpolation_x_m = wx / wsum;
    result_.interpolation_y_m = wy / wsum;
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
      const double da = distance_[static_cast<size_t>(a)], db = distance_[static_cast<size_t>(b)];
      return da < db || (da == db && a < b);
    });
    const double d_min = distance_[static_cast<size_t>(order_[0])];
    count = 0;
    while (count < n) {
      const double d = distance_[static_cast<size_t>(order_[count])];
      if (d + d_min > 0.0 && (d - d_min) / (d + d_min) >= params_.tau_candidate) break;
      ++count;
    }
    // Where every node looks alike (unpainted walls), the ratio test is noise: the
    // min_candidates most alike are tried whatever it says.
    count = std::max(count, std::min(n, static_cast<size_t>(std::max(0, params_.min_candidates))));
  } else {
    std::fill(heading_.begin(), heading_.end(), 0.0);
  }
  result_.candidates =
      static_cast<int>(std::min<size_t>(count, static_cast<size_t>(params_.max_candidates)));
  result_.state = GlobalStartState::kSearching;
  return true;
}

bool GlobalStart::Next() {
  if (result_.state != GlobalStartState::kSearching) return false;
  const size_t seeds = kSeeds.size();
  const size_t total = static_cast<size_t>(result_.candidates) * seeds;
  if (next_ < total) {
    const size_t i = next_++;
    const int k = order_[i / seeds];
    const ReferenceNode& node = (*map_)[static_cast<size_t>(k)];
    if (i % seeds == 0) {
      ++result_.tried;
      reference_ok_ = matcher_.SetReference(node.xs, node.ys);
    }
    if (reference_ok_) {
      // Seeds about the node (its frame): the robot may stand metres from its nearest node.
      const auto& [sx, sy] = kSeeds[i % seeds];
      const Pose2d guess{sx * params_.seed_offset_m, sy * params_.seed_offset_m,
                         heading_[static_cast<size_t>(k)]};
      const MatchResult m = matcher_.Match(guess);
      const double fraction =
          m.points > 0 ? static_cast<double>(m.inliers) / static_cast<double>(m.points) : 0.0;
      if (m.ok && m.covariance.allFinite() && m.rms_m <= params_.max_rms_m &&
          fraction >= params_.min_inlier_fraction && matches_.size() < matches_.capacity()) {
        const double score = fraction - SeenThrough(node, m.pose);
        matches_.push_back({Compose(node.pose, m.pose),
                            CovarianceInParentFrame(m.covariance, node.pose.yaw_rad), score, k});
        ++result_.accepted;
      }
    }
  }
  if (next_ < total) return true;
  Decide();
  return false;
}

size_t GlobalStart::Bin(double x_m, double y_m) {
  const double a = std::atan2(y_m, x_m) + M_PI;  // [0, 2 pi]
  return std::min(kBins - 1, static_cast<size_t>(a / (2.0 * M_PI) * static_cast<double>(kBins)));
}

double GlobalStart::SeenThrough(const ReferenceNode& node, const Pose2d& pose) const {
  // `pose`: the current scan's pose in the node's frame; node points into the current frame.
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  size_t considered = 0, through = 0;
  for (size_t i = 0; i < node.xs.size() && i < node.ys.size(); ++i) {
    const double dx = node.xs[i] - pose.x_m, dy = node.ys[i] - pose.y_m;
    const double x = c * dx + s * dy, y = -s * dx + c * dy;
    const double r = std::hypot(x, y);
    const double seen = bin_range_[Bin(x, y)];
    if (!std::isfinite(seen)) continue;  // no return that way: nothing to say
    ++considered;
    if (seen > r + params_.seen_through_m) ++through;
  }
  return considered == 0 ? 0.0 : static_cast<double>(through) / static_cast<double>(considered);
}

bool GlobalStart::Distinct(const Pose2d& a, const Pose2d& b) const {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) > params_.distinct_m ||
         std::abs(std::remainder(a.yaw_rad - b.yaw_rad, 2.0 * M_PI)) > params_.distinct_rad;
}

void GlobalStart::Decide() {
  if (matches_.empty()) {
    result_.state = GlobalStartState::kNotFound;
    return;
  }
  // The best fit is the start; another pose that fits about as well and lies elsewhere makes
  // it ambiguous.
  const Match* chosen = &matches_[0];
  for (const Match& m : matches_) {
    if (m.score > chosen->score) chosen = &m;
  }
  const Match* other = nullptr;
  for (const Match& m : matches_) {
    if (m.score >= params_.ambiguity_ratio * chosen->score && Distinct(m.pose, chosen->pose) &&
        (other == nullptr || m.score > other->score))
      other = &m;
  }
  result_.pose = chosen->pose;
  result_.covariance = chosen->covariance;
  result_.best_node = chosen->node;
  result_.best_score = chosen->score;
  if (other != nullptr) {
    result_.runner_up = other->pose;
    result_.runner_up_node = other->node;
    result_.runner_up_score = other->score;
  }
  result_.state = other != nullptr ? GlobalStartState::kAmbiguous : GlobalStartState::kLocated;
}

}  // namespace toponav::algorithms
