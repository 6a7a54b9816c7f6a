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
//    camera: every node, in map order. At most max_candidates. By default min_candidates is
//    every node (up to an explored map's 400): the camera only orders them, most alike first.
//    A start whose true place is never tried cannot be found ambiguous, and where the rooms look
//    alike (or there is one paint everywhere) the camera may rank the true place last
//    (AStartWhoseTruePlaceTheCameraRanksLastIsNotLocatedElsewhere).
// 2. Each candidate node k is matched by the laser: the current scan against k's own scan, from
//    each of k's seeds, with the DFC phase heading (eqs. 4.8-4.12; 0 without the camera) and a
//    search over every heading. The seeds cover the free space the map's scans saw, not only
//    the nodes' surroundings: the robot may stand metres from its nearest node, and seeds near
//    the nodes alone miss it (SeedsReachAStartMetresFromItsNode). The seeds are the
//    points of a seed_spacing_m grid (below the matcher's match_start_m convergence radius from
//    any point) within seed_reach_m of a node, each given to the nearest of its three nearest
//    nodes whose scan sees it free (its return in that bearing is seed_clearance_m beyond it, or
//    there is none), plus each node's own position; made once, for the map. A match counts only
//    where the nearest node is a candidate (the camera ruled the others' regions out). The match
//    must have rms <= max_rms_m and an inlier fraction (points within 3 Huber widths of the
//    reference's lines, over all the scan's points) >= min_inlier_fraction. Its score is that
//    fraction minus the fraction of the node's points that the current scan sees through (its
//    return in that bearing lies more than seen_through_m beyond the point): the second term is
//    what tells a room from its mirror image, whose furniture stands where the current scan sees
//    free space. A limit: a start metres from its nodes fits any one of them worse than a twin
//    place standing at a node fits that node, so in a place of look-alike parts the twin can win
//    with no runner-up (on the Explore-Bench loop, a ring symmetric under a quarter turn, a true
//    corner fitted its node 0.87 and a twin corner its own 0.98). Scoring against every node's
//    points fits both alike, but it fits the built-in world's mirror-image rooms alike too (0.95
//    against 1.00), which the node's own score tells apart: not adopted.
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
  int max_candidates = 400;  // an explored map's max_nodes
  int min_candidates = 400;  // every node (see step 1)
  double tau_candidate = 0.5;
  double max_rms_m = 0.08;
  double min_inlier_fraction = 0.6;
  double ambiguity_ratio = 0.95;  // tuned on the built-in world (scripts/bench_global_start.sh)
  double distinct_m = 0.75;
  double distinct_rad = 0.5;
  double match_start_m = 1.0;    // each seed's match converges from this far
  double seed_spacing_m = 1.25;  // grid; at most spacing / sqrt(2) = 0.88 m from a free point
  double seed_reach_m = 4.0;     // seeds this near a node
  double seed_clearance_m = 0.2;
  size_t max_seeds = 6000;  // beyond this the grid's last seeds are dropped (seeds_dropped())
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
  int seeds = 0;       // matches to make in all (the candidates' seeds)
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
  // Seeds of the whole map (step 2), and those the max_seeds cap left out.
  size_t seeds_total() const { return seeds_.size(); }
  size_t seeds_dropped() const { return seeds_dropped_; }

 private:
  struct Seed {
    int node = -1;
    double x_m = 0.0, y_m = 0.0;  // in the node's frame
  };
  void MakeSeeds();
  // The node nearest `pose` (map frame) is a candidate: a match that converged into the region
  // of a node the camera ruled out is not counted (the camera excluded that region).
  bool NearestIsCandidate(const Pose2d& pose) const;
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
  // The nearest return per bearing bin (kBins of range_m) of points in their laser's frame;
  // infinity where there is none.
  static void NearestPerBin(std::span<const double> xs, std::span<const double> ys,
                            std::span<double> range_m);

  const ReferenceMap* map_;
  GlobalStartParams params_;
  ScanMatcher matcher_;
  std::vector<int> order_;        // candidate nodes, best appearance first
  std::vector<double> distance_;  // per node: appearance distance
  std::vector<double> heading_;   // per node: the DFC heading difference (current - node)
  std::vector<Seed> seeds_;       // by node, each node's own position first
  size_t seeds_dropped_ = 0;
  std::vector<int> rank_;           // per node: its place in order_ when a candidate, else -1
  std::vector<size_t> seed_order_;  // this search's seeds (the candidates'), best node first
  int reference_node_ = -1;         // the node whose scan the matcher holds
  std::vector<Match> matches_;      // accepted, capacity one per seed
  bool reference_ok_ = false;
  std::vector<double> bin_range_;  // the current scan's nearest return per bearing bin
  size_t next_ = 0;
  GlobalStartResult result_;
};

}  // namespace toponav::algorithms
