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
}

std::span<const double> ExploredMap::xs(size_t node) const {
  return {xs_.data() + node * params_.max_points, nodes_[node].points};
}
std::span<const double> ExploredMap::ys(size_t node) const {
  return {ys_.data() + node * params_.max_points, nodes_[node].points};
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
    return static_cast<int>(k);
  }
  const ExploredNode& from = nodes_[static_cast<size_t>(parent)];
  Pose2d relative = Between(from.odom, odom);
  if (matcher_.SetReference(this->xs(static_cast<size_t>(parent)),
                            this->ys(static_cast<size_t>(parent))) &&
      matcher_.SetCurrent(this->xs(k), this->ys(k))) {
    const MatchResult m = matcher_.Match(relative);
    const double dx = m.pose.x_m - relative.x_m, dy = m.pose.y_m - relative.y_m;
    const bool good =
        m.ok && m.points > 0 && m.inliers >= params_.min_inliers * static_cast<double>(m.points) &&
        std::hypot(dx, dy) <= params_.max_correction_m &&
        std::abs(WrapAngle(m.pose.yaw_rad - relative.yaw_rad)) <= params_.max_correction_rad;
    if (good) {
      relative = m.pose;
      added.matched = true;
      ++matched_;
    }
  }
  added.pose = Compose(from.pose, relative);
  edges_.push_back({static_cast<uint32_t>(parent), static_cast<uint32_t>(k), relative,
                    std::hypot(relative.x_m, relative.y_m)});
  return static_cast<int>(k);
}

}  // namespace toponav::algorithms
