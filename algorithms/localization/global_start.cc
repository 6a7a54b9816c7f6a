#include "algorithms/localization/global_start.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace toponav::algorithms {
namespace {

constexpr double kNoReturn = std::numeric_limits<double>::infinity();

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
  rank_.assign(n, -1);
  bin_range_.assign(kBins, 0.0);
  MakeSeeds();
  seed_order_.reserve(seeds_.size());
  matches_.reserve(std::max<size_t>(1, seeds_.size()));
}

void GlobalStart::MakeSeeds() {
  const size_t n = map_ == nullptr ? 0 : map_->size();
  if (n == 0) return;
  // Each node's nearest return per bearing bin (its frame): what its scan saw free.
  std::vector<double> node_range(n * kBins);
  const auto range = [&](size_t k, size_t bin) { return node_range[k * kBins + bin]; };
  double x0 = (*map_)[0].pose.x_m, x1 = x0, y0 = (*map_)[0].pose.y_m, y1 = y0;
  for (size_t k = 0; k < n; ++k) {
    const ReferenceNode& node = (*map_)[k];
    NearestPerBin(node.xs, node.ys, std::span<double>(node_range).subspan(k * kBins, kBins));
    x0 = std::min(x0, node.pose.x_m);
    x1 = std::max(x1, node.pose.x_m);
    y0 = std::min(y0, node.pose.y_m);
    y1 = std::max(y1, node.pose.y_m);
  }
  const double reach = params_.seed_reach_m, step = std::max(0.1, params_.seed_spacing_m);
  std::vector<std::vector<Seed>> per_node(n);
  for (size_t k = 0; k < n; ++k) per_node[k].push_back({static_cast<int>(k), 0.0, 0.0});
  std::vector<std::pair<double, size_t>> nearest(n);
  const auto nx = static_cast<long>(std::ceil((x1 - x0 + 2.0 * reach) / step));
  const auto ny = static_cast<long>(std::ceil((y1 - y0 + 2.0 * reach) / step));
  for (long iy = 0; iy <= ny; ++iy) {
    for (long ix = 0; ix <= nx; ++ix) {
      const double gx = x0 - reach + static_cast<double>(ix) * step;
      const double gy = y0 - reach + static_cast<double>(iy) * step;
      for (size_t k = 0; k < n; ++k) {
        const Pose2d& p = (*map_)[k].pose;
        nearest[k] = {std::hypot(gx - p.x_m, gy - p.y_m), k};
      }
      const size_t m = std::min<size_t>(3, n);
      std::partial_sort(nearest.begin(), nearest.begin() + static_cast<long>(m), nearest.end());
      for (size_t j = 0; j < m && nearest[j].first <= reach; ++j) {
        const size_t k = nearest[j].second;
        const Pose2d local = Between((*map_)[k].pose, {gx, gy, 0.0});
        const double r = std::hypot(local.x_m, local.y_m);
        if (r < 0.5 * step) break;  // the node's own seed covers it
        const double seen = range(k, Bin(local.x_m, local.y_m));
        if (seen != kNoReturn && seen < r + params_.seed_clearance_m) continue;
        per_node[k].push_back({static_cast<int>(k), local.x_m, local.y_m});
        break;
      }
    }
  }
  for (const std::vector<Seed>& v : per_node) {
    for (const Seed& seed : v) {
      if (seeds_.size() < params_.max_seeds) {
        seeds_.push_back(seed);
      } else {
        ++seeds_dropped_;
      }
    }
  }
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
  NearestPerBin(xs, ys, bin_range_);  // the current scan's, for the free-space test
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
  // This search's seeds: the candidates', best-looking node first (seeds_ is by node, so the
  // matcher's reference changes once per node).
  std::fill(rank_.begin(), rank_.end(), -1);
  for (int r = 0; r < result_.candidates; ++r)
    rank_[static_cast<size_t>(order_[static_cast<size_t>(r)])] = r;
  seed_order_.clear();
  for (size_t i = 0; i < seeds_.size(); ++i) {
    if (rank_[static_cast<size_t>(seeds_[i].node)] >= 0) seed_order_.push_back(i);
  }
  // std::sort sorts in place (std::stable_sort would allocate); the index breaks ties.
  std::sort(seed_order_.begin(), seed_order_.end(), [&](size_t a, size_t b) {
    const int ra = rank_[static_cast<size_t>(seeds_[a].node)];
    const int rb = rank_[static_cast<size_t>(seeds_[b].node)];
    return ra < rb || (ra == rb && a < b);
  });
  result_.seeds = static_cast<int>(seed_order_.size());
  reference_node_ = -1;
  result_.state = GlobalStartState::kSearching;
  return true;
}

bool GlobalStart::Next() {
  if (result_.state != GlobalStartState::kSearching) return false;
  const size_t total = seed_order_.size();
  if (next_ < total) {
    const Seed& seed = seeds_[seed_order_[next_++]];
    const int k = seed.node;
    const ReferenceNode& node = (*map_)[static_cast<size_t>(k)];
    if (k != reference_node_) {
      ++result_.tried;
      reference_node_ = k;
      reference_ok_ = matcher_.SetReference(node.xs, node.ys);
    }
    if (reference_ok_) {
      const Pose2d guess{seed.x_m, seed.y_m, heading_[static_cast<size_t>(k)]};
      const MatchResult m = matcher_.Match(guess);
      const double fraction =
          m.points > 0 ? static_cast<double>(m.inliers) / static_cast<double>(m.points) : 0.0;
      const Pose2d pose = Compose(node.pose, m.pose);
      if (m.ok && m.covariance.allFinite() && m.rms_m <= params_.max_rms_m &&
          fraction >= params_.min_inlier_fraction && matches_.size() < matches_.capacity() &&
          NearestIsCandidate(pose)) {
        const double score = fraction - SeenThrough(node, m.pose);
        matches_.push_back(
            {pose, CovarianceInParentFrame(m.covariance, node.pose.yaw_rad), score, k});
        ++result_.accepted;
      }
    }
  }
  if (next_ < total) return true;
  Decide();
  return false;
}

bool GlobalStart::NearestIsCandidate(const Pose2d& pose) const {
  const int k = NearestNode(*map_, pose.x_m, pose.y_m, std::numeric_limits<double>::infinity());
  return k >= 0 && rank_[static_cast<size_t>(k)] >= 0;
}

void GlobalStart::NearestPerBin(std::span<const double> xs, std::span<const double> ys,
                                std::span<double> range_m) {
  std::fill(range_m.begin(), range_m.end(), kNoReturn);
  for (size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    double& r = range_m[Bin(xs[i], ys[i])];
    r = std::min(r, std::hypot(xs[i], ys[i]));
  }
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
