#include "algorithms/exploration/explored_map.h"

#include <algorithm>
#include <cmath>

namespace toponav::algorithms {

ExploredMap::ExploredMap(const ExploredMapParams& params)
    : params_(params),
      xs_(params.max_nodes * params.max_points),
      ys_(params.max_nodes * params.max_points),
      matcher_([&] {
        ScanMatchParams m = params.match;
        m.max_points = std::max(m.max_points, params.max_points);
        return m;
      }()) {
  nodes_.reserve(params_.max_nodes);
  edges_.reserve(params_.max_nodes);
  scratch_x_.resize(params_.max_points);
  scratch_y_.resize(params_.max_points);
}

std::span<const double> ExploredMap::xs(size_t node) const {
  return {xs_.data() + node * params_.max_points, nodes_[node].points};
}
std::span<const double> ExploredMap::ys(size_t node) const {
  return {ys_.data() + node * params_.max_points, nodes_[node].points};
}

bool ExploredMap::GoodMatch(size_t reference, const Pose2d& guess, Pose2d* out, int* inliers) {
  if (!matcher_.SetReference(xs(reference), ys(reference))) return false;
  const MatchResult m = matcher_.Match(guess);
  if (inliers != nullptr) *inliers = m.inliers;
  const double dx = m.pose.x_m - guess.x_m, dy = m.pose.y_m - guess.y_m;
  const bool good =
      m.ok && m.points > 0 && m.inliers >= params_.min_inliers * static_cast<double>(m.points) &&
      std::hypot(dx, dy) <= params_.max_correction_m &&
      std::abs(WrapAngle(m.pose.yaw_rad - guess.yaw_rad)) <= params_.max_correction_rad;
  if (good) *out = m.pose;
  return good;
}

int32_t ExploredMap::NearestOther(const Pose2d& estimate, int32_t parent, int32_t self) const {
  int32_t best = -1;
  double best_d = params_.near_m;
  for (size_t j = 0; j < nodes_.size(); ++j) {
    const int32_t i = static_cast<int32_t>(j);
    if (i == parent || i == self) continue;
    const double d =
        std::hypot(nodes_[j].pose.x_m - estimate.x_m, nodes_[j].pose.y_m - estimate.y_m);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

bool ExploredMap::Track(const Pose2d& odom, std::span<const float> xs_in,
                        std::span<const float> ys_in) {
  const int32_t near = NearestOther(Estimate(odom), -1, -1);
  if (near < 0) return false;
  return Reanchor(near, odom, xs_in, ys_in);
}

bool ExploredMap::Reanchor(int32_t node, const Pose2d& odom, std::span<const float> xs_in,
                           std::span<const float> ys_in) {
  if (node < 0 || static_cast<size_t>(node) >= nodes_.size()) return false;
  const ExploredNode& n = nodes_[static_cast<size_t>(node)];
  const Pose2d estimate = Compose(anchor_pose_, Between(anchor_odom_, odom));
  const size_t count = std::min({xs_in.size(), ys_in.size(), params_.max_points});
  for (size_t i = 0; i < count; ++i) {
    scratch_x_[i] = xs_in[i];
    scratch_y_[i] = ys_in[i];
  }
  anchor_odom_ = odom;
  anchor_pose_ = estimate;
  Pose2d relative;
  if (!matcher_.SetCurrent({scratch_x_.data(), count}, {scratch_y_.data(), count}) ||
      !GoodMatch(static_cast<size_t>(node), Between(n.pose, estimate), &relative, nullptr)) {
    return false;
  }
  anchor_pose_ = Compose(n.pose, relative);
  return true;
}

int ExploredMap::Add(const Pose2d& odom, std::span<const float> xs, std::span<const float> ys,
                     int32_t parent, uint32_t base) {
  if (nodes_.size() >= params_.max_nodes) return -1;
  const size_t k = nodes_.size();
  ExploredNode node;
  node.odom = odom;
  node.parent = parent;
  node.base = base;
  node.points = static_cast<uint32_t>(std::min({xs.size(), ys.size(), params_.max_points}));
  double* nx = xs_.data() + k * params_.max_points;
  double* ny = ys_.data() + k * params_.max_points;
  for (size_t i = 0; i < node.points; ++i) {
    nx[i] = xs[i];
    ny[i] = ys[i];
  }
  nodes_.push_back(node);
  ExploredNode& added = nodes_.back();
  if (parent < 0 || static_cast<size_t>(parent) >= k) {
    added.pose = odom;  // the first node: odometry's frame is the map's
    added.parent = -1;
  } else {
    const Pose2d estimate = Compose(anchor_pose_, Between(anchor_odom_, odom));
    added.pose = estimate;
    // Laser pose correction against the parent and the nearest other node within reach; the
    // match with the most inliers places the node.
    const int32_t near = NearestOther(estimate, parent, static_cast<int32_t>(k));
    int best_inliers = -1;
    if (matcher_.SetCurrent(this->xs(k), this->ys(k))) {
      for (int32_t ref : {parent, near}) {
        if (ref < 0) continue;
        const ExploredNode& r = nodes_[static_cast<size_t>(ref)];
        Pose2d relative;
        int inliers = 0;
        if (GoodMatch(static_cast<size_t>(ref), Between(r.pose, estimate), &relative, &inliers) &&
            inliers > best_inliers) {
          best_inliers = inliers;
          added.pose = Compose(r.pose, relative);
        }
      }
    }
    if (best_inliers >= 0) {
      added.matched = true;
      ++matched_;
    }
    const Pose2d relative = Between(nodes_[static_cast<size_t>(parent)].pose, added.pose);
    edges_.push_back({static_cast<uint32_t>(parent), static_cast<uint32_t>(k), relative,
                      std::hypot(relative.x_m, relative.y_m)});
  }
  anchor_pose_ = added.pose;
  anchor_odom_ = odom;
  return static_cast<int>(k);
}

}  // namespace toponav::algorithms
