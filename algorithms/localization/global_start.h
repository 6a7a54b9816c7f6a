// Global start: where on a saved map the robot stands when no start pose is given (issue 15,
// item 2), from the camera's appearance (thesis section 4.2) and laser pose correction (section
// 4.3). Beyond the thesis, which always started from a known pose.
//
// 1. Candidates. With the camera: the reference nodes in order of appearance distance
//    d_i = |I_i - I| (eq. 4.1), kept while (d_i - d_min) / (d_i + d_min) < tau_candidate (the
//    candidate test of F.1 line 20, wider than localization's 0.2 because one wrong-room match
//    is cheap here and a missed true node is not), and at least the min_candidates most alike
//    (where all nodes look alike the test is noise); the complete interpolation (the
//    1 / d^2-weighted mean of every node's position) is reported beside them. Without the
//    camera: every node, in map order. At most max_candidates.
// 2. Each candidate node k is matched by the laser: the current scan against k's own scan, from
//    k's position and from seed_offset_m ahead, behind, left and right of it (the robot may stand
//    metres from its nearest node), with the DFC phase heading (eqs. 4.8-4.12; 0 without the
//    camera) and a search over every heading; the match must have rms <= max_rms_m and an
//    inlier fraction (points within 3 Huber widths of the reference's lines) >=
//    min_inlier_fraction. Its score is that fraction minus the fraction of the node's points
//    that the current scan sees through (its return in that bearing lies more than
//    seen_through_m beyond the point): the second term is what tells a room from its mirror
//    image, whose furniture stands where the current scan sees free space.
// 3. The best fit is the start, unless another match at least distinct_m or distinct_rad away
//    scores >= ambiguity_ratio of it (a room and its mirror image fit the laser about equally):
//    then the start is ambiguous, and rejected. The camera does not overrule the laser here: on
//    the built-in world the node nearest the wrong pose sometimes looked more like the current
//    panorama than the one nearest the truth (its descriptor is rotation-invariant but not
//    position-sharp), so it only narrows the candidates (step 1).
//
// The work is split into steps of one match each (Next) so that a fixed-rate task can run it
// within its budget; everything is sized at construction, Begin and Next do not allocate.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "algorithms/localization/appearance.h"
#include "algorithms/localization/reference_map.h"
#include "algorithms/localization/scan_matcher.h"

namespace toponav::algorithms {

struct GlobalStartParams {
  int max_candidates = 32;
  int min_candidates = 12;
  double tau_candidate = 0.5;
  double max_rms_m = 0.08;
  double min_inlier_fraction = 0.6;
  double ambiguity_ratio = 0.95;  // tuned on the built-in world (scripts/bench_global_start.sh)
  double distinct_m = 0.75;
  double distinct_rad = 0.5;
  double match_start_m = 1.0;  // each seed's match converges from this far
  double seed_offset_m = 1.5;
  double seen_through_m = 0.3;
};

enum class GlobalStartState : uint8_t {
  kIdle = 0,       // Begin not called
  kSearching = 1,  // candidates left
  kLocated = 2,
  kAmbiguous = 3,  // two distinct poses fit about as well
  kNotFound = 4,   // no candidate matched
};
const char* ToString(GlobalStartState state);

struct GlobalStartResult {
  GlobalStartState state = GlobalStartState::kIdle;
  Pose2d pose;                                               // the start (map frame), when located
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of the best match, map frame
  int best_node = -1;
  double best_score = 0.0;
  Pose2d runner_up;  // the best distinct alternative (when ambiguous: the other pose)
  int runner_up_node = -1;
  double runner_up_score = 0.0;
  int candidates = 0;  // to try in all
  int tried = 0;       // candidates matched so far
  int accepted = 0;    // matches that passed the rms and inlier tests
  double interpolation_x_m = 0.0, interpolation_y_m = 0.0;  // complete interpolation (camera)
  bool camera = false;
};

class GlobalStart {
 public:
  GlobalStart(const ReferenceMap* map, const GlobalStartParams& params = {});

  // Starts a search for the scan (robot frame) and, when `current` is not null, the camera's
  // coefficients and descriptor. False (state kNotFound) when the map or the scan is empty.
  bool Begin(std::span<const double> xs, std::span<const double> ys, const Dfc* current_dfc,
             const AppearanceDescriptor* current);
  // Tries the next candidate; false when none is left (the result is then final).
  bool Next();
  // Every remaining candidate at once (tests, tools).
  const GlobalStartResult& Run() {
    while (Next()) {
    }
    return result_;
  }
  const GlobalStartResult& result() const { return result_; }

 private:
  struct Match {
    Pose2d pose;
    Eigen::Matrix3d covariance;
    double score = 0.0;
    int node = -1;
  };
  void Decide();
  bool Distinct(const Pose2d& a, const Pose2d& b) const;
  // The fraction of the node's points the current scan sees through, at `pose` (the current
  // scan's pose in the node's frame).
  double SeenThrough(const ReferenceNode& node, const Pose2d& pose) const;
  static constexpr size_t kBins = 720;
  static size_t Bin(double x_m, double y_m);

  const ReferenceMap* map_;
  GlobalStartParams params_;
  ScanMatcher matcher_;
  std::vector<int> order_;        // candidate nodes, best appearance first
  std::vector<double> distance_;  // per node: appearance distance
  std::vector<double> heading_;   // per node: the DFC heading difference (current - node)
  // The seeds of each candidate, in units of seed_offset_m in the node's frame.
  static constexpr std::array<std::pair<double, double>, 5> kSeeds = {
      {{0.0, 0.0}, {1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}};
  std::vector<Match> matches_;  // accepted, capacity max_candidates x seeds
  bool reference_ok_ = false;
  std::vector<double> bin_range_;  // the current scan's nearest return per bearing bin
  size_t next_ = 0;
  GlobalStartResult result_;
};

}  // namespace toponav::algorithms
