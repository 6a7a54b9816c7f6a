// The topological map exploration builds (thesis section 3.3: G^0(k), the vantage points and
// their relative odometry): one node per canonical appearance, each with its pose estimate, its
// 360 degree scan (and, with the camera, its panorama descriptor), i.e. the reference map that
// localization (chapter 4) uses; edges carry the relative pose and the cost (its length).
//
// A node's pose: the anchor's estimate composed with the odometry since the anchor, then
// corrected by laser pose correction (scan_matcher.h, section 4.3) of the node's scan against
// the parent's and against the nearest other node within near_m (where the robot comes back to
// a place it mapped before); the better match (more inliers) places the node, so drift does not
// grow along the chain. The anchor is the last node added, or the node the robot went back to
// (Reanchor: its scan matched against the node's, so that the odometry of an excursion does not
// enter the next edge), or the nearest node while the robot drives (Track). A correction is kept
// when the match is good (ok, at least min_inliers of the points within reach, and within
// max_correction of odometry); otherwise odometry stands. Never ground truth.
//
// Loop closure: every good match of a new node, against its parent and against each of the
// loop_candidates nearest other nodes, is a constraint of the pose graph (pose_graph.h), and so
// is the odometry along each edge, with sigmas growing with its length. A match against a node
// other than the parent closes a loop: PrepareJob then snapshots the graph, the job optimizes it
// (off the real-time thread, PoseGraphJob::Run), and ApplyJob moves every node to the optimized
// poses, the nodes added since the snapshot with the correction of the last snapshot node, and the
// anchor with its node. Buffers are sized at construction; Add, PrepareJob and ApplyJob do not
// allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/exploration/pose_graph.h"
#include "algorithms/geometry/pose2d.h"
#include "algorithms/localization/scan_matcher.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

inline constexpr size_t kMaxLoopCandidates = 8;

struct ExploredMapParams {
  size_t max_nodes = 400;
  size_t max_points = 1400;  // per node scan
  // Node matches: odometry between nearby nodes is better than the scans along a corridor's axis
  // (scan_matcher.h degenerate_info).
  ScanMatchParams match{.degenerate_info = 2.0};
  double min_inliers = 0.3;  // fraction of the scan's points
  double max_correction_m = 0.5;
  double max_correction_rad = 0.08;
  double near_m = 3.0;          // a node this close (by estimate) is matched against too
  size_t loop_candidates = 3;   // the nearest other nodes within near_m matched at each Add (<= 8)
  bool pose_graph = true;       // optimize the graph when a loop closes
  double match_floor_m = 0.05;  // added to a laser match's covariance (its sigmas' floor)
  double match_floor_rad = 0.02;
  double odom_sigma_m = 0.05;  // odometry along an edge: sigma = base + per_m * length
  double odom_sigma_per_m = 0.05;
  double odom_sigma_rad = 0.02;
  double odom_sigma_rad_per_m = 0.02;
  PoseGraphParams graph;
};

// The config keys of ExploredMapParams (algorithms/param_table.h).
inline ParamRows<ExploredMapParams> ExploredMapParamRows() {
  static const ParamRow<ExploredMapParams> kRows[] = {
      {"explore.pose_graph", &ExploredMapParams::pose_graph, 0, 0, "",
       "optimize the node graph when a loop closes"},
      {"explore.loop_candidates", &ExploredMapParams::loop_candidates, 0, 8, "",
       "nearest other nodes matched at each new node"},
      {"explore.loop_near_m", &ExploredMapParams::near_m, 0.1, 50.0, "m",
       "within this distance of the new node's estimate"},
  };
  return kRows;
}

// The pose graph's constraints a map of these params can hold: per node, odometry and the
// parent's match, and one match per loop candidate.
size_t ConstraintCapacity(const ExploredMapParams& params);

struct ExploredNode {
  Pose2d odom;  // odometry when it was recorded
  Pose2d pose;  // the estimate, in the frame of the first node's odometry
  int32_t parent = -1;
  uint32_t base = 0;  // the explorer's base point
  uint32_t points = 0;
  bool matched = false;  // the estimate used laser pose correction
};

struct ExploredEdge {
  uint32_t from = 0, to = 0;
  Pose2d relative;  // `to` in the frame of `from`
  double cost_m = 0.0;
};

// A snapshot of the graph and the optimized poses; sized at construction, filled by PrepareJob.
struct PoseGraphJob {
  explicit PoseGraphJob(const ExploredMapParams& params);
  // Optimizes the snapshot (allocates: run it on a worker thread).
  void Run();
  std::vector<Pose2d> before, poses;
  std::vector<PoseConstraint> constraints;
  size_t nodes = 0, count = 0;
  PoseGraphParams graph;
  PoseGraphResult result;
};

class ExploredMap {
 public:
  explicit ExploredMap(const ExploredMapParams& params);
  // Adds a node; returns its index, or -1 when the map is full.
  int Add(const Pose2d& odom, std::span<const float> xs, std::span<const float> ys, int32_t parent,
          uint32_t base);
  // The same spread over steps, so that a fixed-rate task stays within its budget: BeginAdd
  // records the node at its odometry estimate, each StepAdd makes one of its laser matches
  // (parent, then loop candidates) and the last one places the node and adds its constraints
  // and edge (true while matches are left). Anything else that needs the matcher or the graph
  // (Track, Reanchor, PrepareJob, ApplyJob, the next BeginAdd) finishes a pending node first.
  int BeginAdd(const Pose2d& odom, std::span<const float> xs, std::span<const float> ys,
               int32_t parent, uint32_t base);
  bool StepAdd();
  void FinishAdd();
  bool adding() const { return pending_.active; }
  // The nodes placed so far (nodes() also holds a node being added, at its odometry estimate).
  size_t complete_nodes() const { return nodes_.size() - (pending_.active ? 1 : 0); }
  const std::vector<ExploredNode>& nodes() const { return nodes_; }
  const std::vector<ExploredEdge>& edges() const { return edges_; }
  // The robot is back at `node` (odometry `odom`, scan xs/ys): the next node's odometry counts
  // from here, after matching this scan against the node's. False (anchor unchanged but for the
  // odometry) when the match is not good.
  bool Reanchor(int32_t node, const Pose2d& odom, std::span<const float> xs,
                std::span<const float> ys);
  // Keeps the anchor fresh while the robot drives: the current scan matched against the node
  // nearest the current estimate (Reanchor with that node). False when there is none in reach
  // or the match is not good.
  bool Track(const Pose2d& odom, std::span<const float> xs, std::span<const float> ys);
  // The current estimate of the robot's pose from the anchor and odometry.
  Pose2d Estimate(const Pose2d& odom) const {
    return Compose(anchor_pose_, Between(anchor_odom_, odom));
  }
  std::span<const double> xs(size_t node) const;
  std::span<const double> ys(size_t node) const;
  size_t matched() const { return matched_; }
  // The odometry's path length so far: an edge's odometry sigma grows with the path driven since
  // the anchor, not with the straight distance. Set before Add, Reanchor and Track.
  void SetPathLength(double path_m) { path_m_ = path_m; }
  const std::vector<PoseConstraint>& constraints() const { return constraints_; }
  size_t loop_closures() const { return loop_closures_; }
  size_t optimizations() const { return optimizations_; }
  // True when a loop closed since the last PrepareJob (and the pose graph is on).
  bool wants_optimization() const { return params_.pose_graph && loop_pending_; }
  // Copies the graph into `job` and clears the request.
  void PrepareJob(PoseGraphJob* job);
  // Moves the nodes and the anchor to the job's result (nothing when the solve failed).
  void ApplyJob(const PoseGraphJob& job);
  // PrepareJob, Run and ApplyJob in this thread (tests, tools).
  void Optimize(PoseGraphJob* job);

 private:
  ExploredMapParams params_;
  std::vector<ExploredNode> nodes_;
  std::vector<ExploredEdge> edges_;
  std::vector<double> xs_, ys_;  // max_nodes * max_points each
  ScanMatcher matcher_;
  size_t matched_ = 0;
  std::vector<PoseConstraint> constraints_;
  size_t loop_closures_ = 0, optimizations_ = 0;
  bool loop_pending_ = false;
  Pose2d anchor_pose_, anchor_odom_;  // an estimate and the odometry at that moment
  int32_t anchor_node_ = -1;          // the node anchor_pose_ was placed from
  Pose2d anchor_rel_;                 // anchor_pose_ in the frame of anchor_node_
  double path_m_ = 0.0, anchor_path_m_ = 0.0;
  // Sets the anchor, keeping it relative to `node` so that an optimization moves it along.
  void SetAnchor(const Pose2d& pose, const Pose2d& odom, int32_t node);
  std::vector<double> scratch_x_, scratch_y_;  // Reanchor's current scan
  // A node being added (BeginAdd .. StepAdd): its matches so far.
  struct Pending {
    bool active = false;
    bool scan_ok = false;
    Pose2d odom, estimate;
    double path_m = 0.0;  // the odometry's path length at BeginAdd
    int32_t refs[1 + kMaxLoopCandidates] = {};
    size_t n_refs = 0, next = 0;
    Pose2d relatives[1 + kMaxLoopCandidates];
    Eigen::Matrix3d covariances[1 + kMaxLoopCandidates];
    bool good[1 + kMaxLoopCandidates] = {};
    int inliers[1 + kMaxLoopCandidates] = {};
  };
  Pending pending_;
  void CompleteAdd();
  // Matches the current points (already set) against `reference`'s scan from `guess`; true and
  // *out when good.
  bool GoodMatch(size_t reference, const Pose2d& guess, Pose2d* out, int* inliers,
                 Eigen::Matrix3d* covariance = nullptr);
  // Up to `count` (<= kMaxLoopCandidates) nodes nearest `estimate` within near_m, nearest first,
  // other than `parent` and `self`; returns how many were written to `out`.
  size_t NearestOthers(const Pose2d& estimate, int32_t parent, int32_t self, size_t count,
                       int32_t* out) const;
};

}  // namespace toponav::algorithms
