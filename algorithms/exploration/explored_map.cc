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
  params_.loop_candidates = std::min(params_.loop_candidates, kMaxLoopCandidates);
  constraints_.reserve(ConstraintCapacity(params_));
  scratch_x_.resize(params_.max_points);
  scratch_y_.resize(params_.max_points);
}

std::span<const double> ExploredMap::xs(size_t node) const {
  return {xs_.data() + node * params_.max_points, nodes_[node].points};
}
std::span<const double> ExploredMap::ys(size_t node) const {
  return {ys_.data() + node * params_.max_points, nodes_[node].points};
}

bool ExploredMap::GoodMatch(size_t reference, const Pose2d& guess, Pose2d* out, int* inliers,
                            Eigen::Matrix3d* covariance) {
  if (!matcher_.SetReference(xs(reference), ys(reference))) return false;
  const MatchResult m = matcher_.Match(guess);
  if (inliers != nullptr) *inliers = m.inliers;
  const double dx = m.pose.x_m - guess.x_m, dy = m.pose.y_m - guess.y_m;
  const bool good =
      m.ok && m.points > 0 && m.inliers >= params_.min_inliers * static_cast<double>(m.points) &&
      std::hypot(dx, dy) <= params_.max_correction_m &&
      std::abs(WrapAngle(m.pose.yaw_rad - guess.yaw_rad)) <= params_.max_correction_rad;
  if (good) *out = m.pose;
  if (good && covariance != nullptr) *covariance = m.covariance;
  return good;
}

size_t ExploredMap::NearestOthers(const Pose2d& estimate, int32_t parent, int32_t self,
                                  size_t count, int32_t* out) const {
  count = std::min(count, kMaxLoopCandidates);
  if (count == 0) return 0;
  double d_out[kMaxLoopCandidates];
  size_t n = 0;
  for (size_t j = 0; j < nodes_.size(); ++j) {
    const int32_t i = static_cast<int32_t>(j);
    if (i == parent || i == self) continue;
    const double d =
        std::hypot(nodes_[j].pose.x_m - estimate.x_m, nodes_[j].pose.y_m - estimate.y_m);
    if (d >= params_.near_m) continue;
    // Insertion into the sorted short list, dropping the farthest when full.
    size_t at = n;
    while (at > 0 && d_out[at - 1] > d) --at;
    if (at >= count) continue;
    const size_t last = std::min(n, count - 1);
    for (size_t m = last; m > at; --m) {
      d_out[m] = d_out[m - 1];
      out[m] = out[m - 1];
    }
    d_out[at] = d;
    out[at] = i;
    n = std::min(n + 1, count);
  }
  return n;
}

void ExploredMap::SetAnchor(const Pose2d& pose, const Pose2d& odom, int32_t node) {
  anchor_pose_ = pose;
  anchor_odom_ = odom;
  anchor_node_ = node;
  anchor_path_m_ = path_m_;
  if (node >= 0) anchor_rel_ = Between(nodes_[static_cast<size_t>(node)].pose, pose);
}

bool ExploredMap::Track(const Pose2d& odom, std::span<const float> xs_in,
                        std::span<const float> ys_in) {
  FinishAdd();
  int32_t near = -1;
  if (NearestOthers(Estimate(odom), -1, -1, 1, &near) == 0) return false;
  return Reanchor(near, odom, xs_in, ys_in);
}

bool ExploredMap::Reanchor(int32_t node, const Pose2d& odom, std::span<const float> xs_in,
                           std::span<const float> ys_in) {
  FinishAdd();
  if (node < 0 || static_cast<size_t>(node) >= nodes_.size()) return false;
  const ExploredNode& n = nodes_[static_cast<size_t>(node)];
  const Pose2d estimate = Compose(anchor_pose_, Between(anchor_odom_, odom));
  const size_t count = std::min({xs_in.size(), ys_in.size(), params_.max_points});
  for (size_t i = 0; i < count; ++i) {
    scratch_x_[i] = xs_in[i];
    scratch_y_[i] = ys_in[i];
  }
  SetAnchor(estimate, odom, anchor_node_);
  Pose2d relative;
  if (!matcher_.SetCurrent({scratch_x_.data(), count}, {scratch_y_.data(), count}) ||
      !GoodMatch(static_cast<size_t>(node), Between(n.pose, estimate), &relative, nullptr)) {
    return false;
  }
  SetAnchor(Compose(n.pose, relative), odom, node);
  return true;
}

int ExploredMap::Add(const Pose2d& odom, std::span<const float> xs, std::span<const float> ys,
                     int32_t parent, uint32_t base) {
  const int k = BeginAdd(odom, xs, ys, parent, base);
  FinishAdd();
  return k;
}

int ExploredMap::BeginAdd(const Pose2d& odom, std::span<const float> xs, std::span<const float> ys,
                          int32_t parent, uint32_t base) {
  FinishAdd();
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
    SetAnchor(added.pose, odom, static_cast<int32_t>(k));
    return static_cast<int>(k);
  }
  // Laser pose correction against the parent and the nearest other nodes within reach, one
  // match per StepAdd; the match with the most inliers places the node, and every good match is
  // a constraint.
  Pending& p = pending_;
  p = Pending{};
  p.active = true;
  p.odom = odom;
  p.path_m = path_m_;
  p.estimate = Compose(anchor_pose_, Between(anchor_odom_, odom));
  added.pose = p.estimate;
  p.refs[0] = parent;
  p.n_refs = 1 + NearestOthers(p.estimate, parent, static_cast<int32_t>(k), params_.loop_candidates,
                               p.refs + 1);
  p.scan_ok = matcher_.SetCurrent(this->xs(k), this->ys(k));
  return static_cast<int>(k);
}

bool ExploredMap::StepAdd() {
  Pending& p = pending_;
  if (!p.active) return false;
  if (p.scan_ok && p.next < p.n_refs) {
    const size_t m = p.next++;
    const ExploredNode& r = nodes_[static_cast<size_t>(p.refs[m])];
    p.good[m] = GoodMatch(static_cast<size_t>(p.refs[m]), Between(r.pose, p.estimate),
                          &p.relatives[m], &p.inliers[m], &p.covariances[m]);
    if (p.next < p.n_refs) return true;
  }
  CompleteAdd();
  return false;
}

void ExploredMap::FinishAdd() {
  while (StepAdd()) {
  }
}

void ExploredMap::CompleteAdd() {
  Pending& p = pending_;
  p.active = false;
  const size_t k = nodes_.size() - 1;  // nothing is added while a node is pending
  ExploredNode& added = nodes_[k];
  const int32_t parent = p.refs[0];
  int best_inliers = -1;
  for (size_t m = 0; m < p.n_refs; ++m) {
    if (p.good[m] && p.inliers[m] > best_inliers) {
      best_inliers = p.inliers[m];
      added.pose = Compose(nodes_[static_cast<size_t>(p.refs[m])].pose, p.relatives[m]);
    }
  }
  if (best_inliers >= 0) {
    added.matched = true;
    ++matched_;
  }
  const Pose2d& parent_pose = nodes_[static_cast<size_t>(parent)].pose;
  // Odometry along every edge: it holds what a match cannot see (along a corridor).
  // (The anchor has not moved since BeginAdd: whatever would move it finishes this node first.)
  const Pose2d odometry = Between(parent_pose, p.estimate);
  const double length_m =
      std::max(std::hypot(odometry.x_m, odometry.y_m), p.path_m - anchor_path_m_);
  constraints_.push_back(
      {static_cast<uint32_t>(parent), static_cast<uint32_t>(k), odometry,
       SqrtInformation(params_.odom_sigma_m + params_.odom_sigma_per_m * length_m,
                       params_.odom_sigma_rad + params_.odom_sigma_rad_per_m * length_m),
       false});
  if (p.good[0]) {
    constraints_.push_back(
        {static_cast<uint32_t>(parent), static_cast<uint32_t>(k), p.relatives[0],
         SqrtInformation(p.covariances[0], params_.match_floor_m, params_.match_floor_rad), false});
  }
  for (size_t m = 1; m < p.n_refs; ++m) {
    if (!p.good[m]) continue;
    constraints_.push_back(
        {static_cast<uint32_t>(p.refs[m]), static_cast<uint32_t>(k), p.relatives[m],
         SqrtInformation(p.covariances[m], params_.match_floor_m, params_.match_floor_rad), true});
    ++loop_closures_;
    loop_pending_ = true;
  }
  const Pose2d relative = Between(parent_pose, added.pose);
  edges_.push_back({static_cast<uint32_t>(parent), static_cast<uint32_t>(k), relative,
                    std::hypot(relative.x_m, relative.y_m)});
  // The anchor: the node, as of the odometry and path when it was recorded.
  SetAnchor(added.pose, p.odom, static_cast<int32_t>(k));
  anchor_path_m_ = p.path_m;
}

size_t ConstraintCapacity(const ExploredMapParams& params) {
  return params.max_nodes * (2 + std::min(params.loop_candidates, kMaxLoopCandidates));
}

PoseGraphJob::PoseGraphJob(const ExploredMapParams& params)
    : before(params.max_nodes),
      poses(params.max_nodes),
      constraints(ConstraintCapacity(params)),
      graph(params.graph) {}

void PoseGraphJob::Run() {
  result = OptimizePoseGraph(std::span<Pose2d>(poses.data(), nodes),
                             std::span<const PoseConstraint>(constraints.data(), count), graph);
}

void ExploredMap::PrepareJob(PoseGraphJob* job) {
  FinishAdd();
  loop_pending_ = false;
  job->nodes = std::min(nodes_.size(), job->poses.size());
  for (size_t i = 0; i < job->nodes; ++i) job->before[i] = job->poses[i] = nodes_[i].pose;
  job->count = std::min(constraints_.size(), job->constraints.size());
  std::copy_n(constraints_.begin(), job->count, job->constraints.begin());
  job->result = {};
}

void ExploredMap::ApplyJob(const PoseGraphJob& job) {
  FinishAdd();
  if (!job.result.ok || job.nodes == 0 || job.nodes > nodes_.size()) return;
  ++optimizations_;
  for (size_t i = 0; i < job.nodes; ++i) nodes_[i].pose = job.poses[i];
  // Nodes added while the job ran move with the last node of the snapshot.
  const Pose2d& old_last = job.before[job.nodes - 1];
  const Pose2d& new_last = job.poses[job.nodes - 1];
  for (size_t i = job.nodes; i < nodes_.size(); ++i) {
    nodes_[i].pose = Compose(new_last, Between(old_last, nodes_[i].pose));
  }
  for (ExploredEdge& e : edges_) {
    e.relative = Between(nodes_[e.from].pose, nodes_[e.to].pose);
    e.cost_m = std::hypot(e.relative.x_m, e.relative.y_m);
  }
  if (anchor_node_ >= 0) {
    anchor_pose_ = Compose(nodes_[static_cast<size_t>(anchor_node_)].pose, anchor_rel_);
  }
}

void ExploredMap::Optimize(PoseGraphJob* job) {
  PrepareJob(job);
  job->Run();
  ApplyJob(*job);
}

}  // namespace toponav::algorithms
