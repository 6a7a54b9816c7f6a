// `toponav bench scan-match`: laser pose correction on real logs (issue "Localization", item
// "Real laser data"). For scan pairs `gap` apart the reference relative pose comes from the log's
// corrected poses; the guess is that pose perturbed by perturb_m (random direction) and
// +-perturb_rad; each method recovers it and is scored (success: within 0.1 m and 0.05 rad).
// Methods, all on the same pairs in the same run: "disk" (the thesis's figures F.5-F.8 alone),
// "disk-irls" (disks then the allocation-free refinement the task runs), "disk-ceres" (disks
// then the Ceres refinement) and the peer "pcl-icp" (PCL IterativeClosestPoint). With
// relations and stamps, each method's sequential matches are chained into a trajectory and
// scored with the relation metric of Kuemmerle et al. 2009.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace toponav::app::bench {

struct BenchScanMatchArgs {
  std::string carmen;      // CARMEN log (.log or .log.gz)
  std::string breezyslam;  // BreezySLAM exp.dat (reference poses: wheel odometry)
  int gap = 1;
  double perturb_m = 0.3;
  double perturb_rad = 0.3;
  uint64_t seed = 1;
  int max_pairs = 0;  // 0: every pair
  std::string relations;
  std::string stamps;
};

int BenchScanMatch(const BenchScanMatchArgs& args, nlohmann::json* out);

}  // namespace toponav::app::bench
