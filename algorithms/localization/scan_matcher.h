// Laser pose correction against a reference node's scan (thesis section 4.3, figures F.5-F.8),
// then a point-to-line refinement.
//
// Stage 1, the thesis's disk matching. Both scans are covered with disks (section 2.4). The
// current disks are moved into the reference frame by the guess (eq. 4.13). Then, up to N_max
// times: the heading theta maximising the number of current disks with a reference disk within
// match_m (eq. 4.14, tau_e epsilon) is searched in steps of 0.03 rad, over the whole circle the
// first time (or +-heading_window_rad when the guess's heading is trusted) and within
// +-local_window_rad after, taking the middle of the widest plateau of
// maxima (F.7); the disks are turned by theta about the robot's estimated position (F.7 line 6
// prints R_i O^r, the reference disks: the current ones are meant); the matched pairs
// (F.5-F.6, eqs. 4.15-4.17) give the translation delta_c = (1/N) sum (pi(o_j) - o_j) (eq. 4.20
// with the errata's 1/N); the disks move by delta_c. It stops when |delta_c| < tau_c and theta = 0
// (with match_start_m, once that happens at match_m).
//
// Stage 2, refinement (beyond the thesis): iteratively reweighted least squares on the residuals
//     r_i = n_i . (R(theta) p_i + t - q_i)
// with q_i the nearest reference point and n_i the normal of the reference scan's local line
// there (PCA of its neighbours along the scan), Huber weights and a correspondence radius that
// shrinks from correspond_m to correspond_min_m; a pair counts only when the current scan's origin
// is on the side of the reference line that the reference laser saw. The same residual is
// PointToLineCost, which ceres_refine.h solves with Ceres; a test checks that both agree. The
// covariance is sigma^2 (J^T W J)^-1 with sigma^2 the weighted residual variance.
//
// Degeneracy (beyond the thesis; Zhang, Kaess and Singh, "On degeneracy of optimization-based
// state estimation problems", ICRA 2016): in a corridor the lines' normals all lie across it, so
// J^T W J's translation block (heading marginalized) has an eigenvalue near 0 along the axis. The
// point-to-line steps then slide along it by noise (0.2-0.45 m between nodes 5 m apart, measured
// from the true pose on the Explore-Bench loop), and sigma^2 (J^T W J)^-1 still reports
// millimetres. Below degenerate_info the step is restricted to the constrained directions, the
// guess's position along the axis is kept, and the covariance says the match does not know it.
// All buffers are sized at construction; nothing allocates after it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/localization/point_hash.h"
#include "algorithms/localization/radius_cover.h"
#include "algorithms/navigation/covering_disks.h"
#include "algorithms/param_table.h"

namespace toponav::algorithms {

struct ScanMatchParams {
  CoveringParams covering{0.05, 0.2, 0.025};
  double heading_step_rad = 0.03;    // Delta alpha (section 4.3)
  double heading_window_rad = M_PI;  // first search: +-this about the guess (pi: any heading)
  double local_window_rad = 0.09;    // heading search after the first iteration
  double match_m = 0.4;              // tau_e epsilon of eq. 4.14
  // Beyond the thesis: start with this larger radius (0: match_m) and shrink it by 0.6 each time
  // the iteration settles, for guesses further off than match_m (sequential scans far apart).
  double match_start_m = 0.0;
  double tau_c_m = 0.01;  // convergence of delta_c
  int n_max = 50;
  int refine_iterations = 20;
  double correspond_m = 0.5;  // first refinement round's correspondence radius
  double correspond_min_m = 0.15;
  double huber_m = 0.05;
  double normal_radius_m = 0.3;  // reference neighbours used for a normal
  // Beyond the thesis: a translation direction with less information than this (in points whose
  // line normal lies along it, the heading marginalized out) is unconstrained by the scans (a
  // corridor's axis). The refinement does not step along it, Match keeps the guess's position
  // along it, and the covariance gives it degenerate_sigma_m. For a guess that is better along
  // such a direction than the scans (odometry between nearby nodes: exploration uses 2); counted
  // over the whole scan when refine_spacing_m thins it; 0, the
  // default: off (from a guess 0.3 m off, the Intel corridors' weak features still place 3 % more
  // pairs than the guess would).
  double degenerate_info = 0.0;
  double degenerate_sigma_m = 1.0;
  size_t max_points = 4096;
  // Beyond the thesis: the refinement uses the current scan's points at least this far apart in
  // scan order (0: every point). Near a wall a URG-04LX's returns are a centimetre apart; a
  // thinned scan constrains the pose as well and costs a fraction (the laser_loc task's budget).
  double refine_spacing_m = 0.0;
};

// The config keys of ScanMatchParams (algorithms/param_table.h).
inline ParamRows<ScanMatchParams> ScanMatchParamRows() {
  static const ParamRow<ScanMatchParams> kRows[] = {
      {"match_degenerate_info", &ScanMatchParams::degenerate_info, 0.0, 1e4, "",
       "a direction the scan constrains less than this keeps the guess's position (0: off)"},
  };
  return kRows;
}

struct MatchResult {
  Pose2d pose;  // the current scan's pose in the reference frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
  int disks_current = 0;
  int disks_reference = 0;
  int disks_matched = 0;
  int inliers = 0;     // points with a correspondence within 3 Huber widths
  int points = 0;      // current points used
  double rms_m = 0.0;  // weighted residual RMS
  int iterations = 0;
  bool ok = false;
  // The refinement found a direction the scans do not constrain (see degenerate_info): its unit
  // vector in the reference frame.
  bool degenerate = false;
  double degenerate_dx = 0.0, degenerate_dy = 0.0;
  // The translation information's smaller eigenvalue (heading marginalized; in points whose
  // normal lies along it) at the refinement's last step.
  double min_info = 0.0;
};

// One reference-point correspondence of the refinement (also what the Ceres variant solves).
struct LineCorrespondence {
  double px, py;  // current point, current frame
  double qx, qy;  // reference point, reference frame
  double nx, ny;  // unit normal of the reference line at q
};

// A match's covariance (over x, y, yaw in the reference's frame) in the frame the reference node
// is placed in at heading `reference_yaw_rad` (the map's): R C R^T with R the rotation about z.
Eigen::Matrix3d CovarianceInParentFrame(const Eigen::Matrix3d& covariance,
                                        double reference_yaw_rad);

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatchParams& params = {});

  // Points in scan order (the reference node's frame / the current robot frame). False when the
  // scan has fewer than 10 points or no disks.
  bool SetReference(std::span<const double> xs, std::span<const double> ys);
  bool SetCurrent(std::span<const double> xs, std::span<const double> ys);

  // Stage 1 from `guess` (the current scan's pose in the reference frame).
  MatchResult MatchDisks(const Pose2d& guess);
  // Stage 2 from `start`.
  MatchResult Refine(const Pose2d& start);
  // Both stages; the refinement starts from the disk result when it matched, else the guess.
  MatchResult Match(const Pose2d& guess);

  // The correspondences at `pose` within radius_m (for the Ceres refinement); returns how many.
  size_t Correspondences(const Pose2d& pose, double radius_m,
                         std::span<LineCorrespondence> out) const;
  const ScanMatchParams& params() const { return params_; }
  // Turns the degeneracy handling on (ScanMatchParams::degenerate_info) or off (0) for the
  // following matches: laser_loc keeps it off until its prior has been anchored.
  void set_degenerate_info(double info) { params_.degenerate_info = info; }
  size_t current_points() const { return cur_n_; }

 private:
  int CountMatches(const Pose2d& robot, double theta, double radius_m) const;
  // The heading turn within +-window_rad (steps of heading_step_rad) that the most current disks
  // agree with at radius_m (eq. 4.14, F.7).
  double BestHeading(const Pose2d& robot, double window_rad, double radius_m);
  // Reference point j's surface faces the current scan's origin at `pose`: the two lasers saw the
  // same side of it (a thin wall seen from both sides must not pair its two faces).
  bool FacesSensor(size_t j, const Pose2d& pose) const;
  void ComputeNormals();
  // One Gauss-Newton linearization of the point-to-line residuals at `pose` (Huber weights).
  struct NormalEquations {
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    double sum_wr2 = 0.0;
    int used = 0, inliers = 0;
  };
  NormalEquations Linearize(const Pose2d& pose, double radius_m) const;

  ScanMatchParams params_;
  std::vector<float> fx_, fy_;  // scratch for covering
  std::vector<Disk> ref_disks_, cur_disks_;
  size_t ref_disk_n_ = 0, cur_disk_n_ = 0;
  std::vector<double> ref_dx_, ref_dy_;  // reference disk centres
  PointHash ref_disk_hash_;
  RadiusCover ref_cover_;  // the reference disks' balls at the heading search's radius
  std::vector<double> ref_x_, ref_y_, ref_nx_, ref_ny_;
  std::vector<uint8_t> ref_normal_ok_;
  size_t ref_n_ = 0;
  PointHash ref_hash_;
  std::vector<double> cur_x_, cur_y_;
  size_t cur_n_ = 0;
  double point_weight_ = 1.0;  // the current scan's points per point kept for the refinement
  std::vector<double> moved_x_, moved_y_;  // current disks during stage 1
};

}  // namespace toponav::algorithms
