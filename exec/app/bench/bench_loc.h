// `toponav bench loc`: the thesis's localization protocol (section 4.5) in simulation. Reference
// nodes every 0.2 m along the scenario's tour (start, then each goal), each with its true pose, a
// 360-degree laser scan and the camera's panorama rendered in the world; test poses halfway
// between nodes, moved sideways by up to 5 cm and turned by up to 0.3 rad. For each test pose:
//   camera: position by complete and by local interpolation, heading from the DFC phase against
//           the most similar node k*;
//   laser:  the pose in k*'s frame from a guess perturbed by --perturb-m / --perturb-rad, by the
//           disk matcher with the allocation-free refinement, and by PCL's ICP (the peer);
//   fused:  the EKF started at the perturbed guess (odometry) and updated with the camera pose
//           and the laser pose with their covariances.
// Errors are against ground truth; CPU time per stage is reported as p50 / p99.
//
// With `map` (a map file saved by `sim --mission explore --save-map`), the reference nodes are
// the ones the exploring robot recorded, at the poses its own pose graph gave them (placed in the
// world by the map's world origin), and the test poses lie along the map's edges at 1/4, 1/2 and
// 3/4 of each: localization on the robot's own map, whose node errors the errors include.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "exec/app/config/config.h"

namespace toponav::app::bench {

struct BenchLocArgs {
  Config config;
  std::string scenario;  // the world (and, without `map`, the tour carrying the nodes)
  std::string world;     // with `map`: the world instead of the scenario's
  std::string map;       // empty: the survey at known poses
  double spacing_m = 0.2;
  double perturb_m = 0.3;
  double perturb_rad = 0.3;
  uint64_t seed = 1;
};

int BenchLoc(const BenchLocArgs& args, nlohmann::json* out);

}  // namespace toponav::app::bench
