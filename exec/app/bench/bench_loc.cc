#include "exec/app/bench/bench_loc.h"
#include "exec/app/bench/sim_probe.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "algorithms/localization/appearance.h"
#include "algorithms/localization/pose_ekf.h"
#include "algorithms/localization/scan_matcher.h"
#include "exec/app/bench/pcl_icp.h"
#include "exec/app/bench/reference_survey.h"
#include "exec/app/mapfile/map_file.h"
#include "exec/app/mapfile/mission_map.h"
#include "exec/app/report/sample_stats.h"
#include "exec/app/session/session.h"
#include "exec/clock.h"
#include "exec/rng.h"
#include "hal/sim/sim_camera.h"

namespace toponav::app::bench {

namespace {

using algorithms::Between;
using algorithms::Compose;
using algorithms::Pose2d;
using algorithms::WrapAngle;

// This thread's CPU time, the clock the executive's statistics use.
double CpuUs() { return exec::ToMicroseconds(exec::ThreadCpuNow()); }

// Errors and CPU times of every stage, one sample per test pose.
struct LocStats {
  Series cam_complete, cam_local, cam_heading, laser_t, laser_r, icp_t, icp_r, fused_t, fused_r,
      guess_t;
  Series us_dfc, us_interp, us_heading, us_laser, us_icp, us_ekf;
  int laser_ok = 0, tests = 0;
};

// What the bench holds across test poses: the nodes, their appearance and the renderers.
struct LocBench {
  const BenchLocArgs& args;
  const hal::sim::World& world;
  const algorithms::ReferenceMap& nodes;
  std::vector<algorithms::AppearanceNode> appearance;
  exec::Rng rng;
  hal::sim::SimCamera camera;
  algorithms::DfcComputer dfc{hal::Panorama::kWidth, hal::Panorama::kHeight};
  std::unique_ptr<hal::Panorama> pano = std::make_unique<hal::Panorama>();
  algorithms::ScanMatcher matcher;
  LocStats stats;

  // Test poses, their scans and panoramas come from generators of their own.
  LocBench(const BenchLocArgs& a, const hal::sim::World& w, const algorithms::ReferenceMap& n)
      : args(a),
        world(w),
        nodes(n),
        rng(a.seed + 1),
        camera(hal::sim::SimCameraParams{}, a.seed + 1) {
    for (const algorithms::ReferenceNode& node : nodes)
      appearance.push_back({node.pose, node.descriptor});
  }

  // The camera: DFC, position by local (and complete) interpolation, heading against k*.
  struct CameraFix {
    algorithms::InterpolationResult local;
    double yaw_rad = 0.0;
    const algorithms::ReferenceNode* ref = nullptr;
  };
  CameraFix Camera(const Pose2d& truth) {
    double t0 = CpuUs();
    camera.Render(world.grid, truth.x_m, truth.y_m, truth.yaw_rad, pano.get());
    algorithms::Dfc here;
    dfc.Compute(pano->gray, hal::Panorama::kWidth, hal::Panorama::kHeight, &here);
    const algorithms::AppearanceDescriptor desc = algorithms::Describe(here);
    stats.us_dfc.Add(CpuUs() - t0);
    CameraFix fix;
    t0 = CpuUs();
    fix.local = algorithms::LocalInterpolation(appearance, desc);
    stats.us_interp.Add(CpuUs() - t0);
    const algorithms::InterpolationResult complete =
        algorithms::CompleteInterpolation(appearance, desc);
    stats.cam_local.Add(std::hypot(fix.local.x_m - truth.x_m, fix.local.y_m - truth.y_m));
    stats.cam_complete.Add(std::hypot(complete.x_m - truth.x_m, complete.y_m - truth.y_m));
    fix.ref = &nodes[static_cast<size_t>(std::max(0, fix.local.best_node))];
    t0 = CpuUs();
    fix.yaw_rad =
        WrapAngle(fix.ref->pose.yaw_rad + algorithms::HeadingDifference(fix.ref->dfc, here));
    stats.us_heading.Add(CpuUs() - t0);
    stats.cam_heading.Add(std::abs(WrapAngle(fix.yaw_rad - truth.yaw_rad)));
    return fix;
  }

  // The laser from a guess perturbed by --perturb-m (any direction) and +-perturb-rad, against
  // k* (the survey, as the thesis) or, on a saved map, against the node nearest the guess (as the
  // stack's laser_loc picks it); PCL's ICP from the same guess.
  struct LaserFix {
    Pose2d guess, pose;
    algorithms::MatchResult match;
    const algorithms::ReferenceNode* ref = nullptr;
  };
  LaserFix Laser(const Pose2d& truth, const algorithms::ReferenceNode* camera_ref) {
    std::vector<double> scan_x, scan_y;
    SimulatedScan(world.grid, truth, &rng, &scan_x, &scan_y);
    const double dir = rng.Uniform(0.0, 2.0 * M_PI);
    const double turn = (rng.Uniform() < 0.5 ? -1 : 1) * args.perturb_rad;
    const algorithms::ReferenceNode* r = camera_ref;
    Pose2d rel_guess;
    if (r != nullptr) {
      const Pose2d rel_truth = Between(r->pose, truth);
      rel_guess = {rel_truth.x_m + args.perturb_m * std::cos(dir),
                   rel_truth.y_m + args.perturb_m * std::sin(dir),
                   WrapAngle(rel_truth.yaw_rad + turn)};
    } else {
      const Pose2d guess{truth.x_m + args.perturb_m * std::cos(dir),
                         truth.y_m + args.perturb_m * std::sin(dir),
                         WrapAngle(truth.yaw_rad + turn)};
      r = &nodes[static_cast<size_t>(
          std::max(0, algorithms::NearestNode(nodes, guess.x_m, guess.y_m, 1e9)))];
      rel_guess = Between(r->pose, guess);
    }
    const algorithms::ReferenceNode& ref = *r;
    LaserFix fix;
    fix.ref = r;
    fix.guess = Compose(ref.pose, rel_guess);
    stats.guess_t.Add(std::hypot(fix.guess.x_m - truth.x_m, fix.guess.y_m - truth.y_m));
    double t0 = CpuUs();
    matcher.SetReference(ref.xs, ref.ys);
    matcher.SetCurrent(scan_x, scan_y);
    fix.match = matcher.Match(rel_guess);
    stats.us_laser.Add(CpuUs() - t0);
    fix.pose = Compose(ref.pose, fix.match.pose);
    stats.laser_ok += fix.match.ok ? 1 : 0;
    stats.laser_t.Add(std::hypot(fix.pose.x_m - truth.x_m, fix.pose.y_m - truth.y_m));
    stats.laser_r.Add(std::abs(WrapAngle(fix.pose.yaw_rad - truth.yaw_rad)));
    t0 = CpuUs();
    const IcpResult icp = PclIcp(ref.xs, ref.ys, scan_x, scan_y, rel_guess);
    stats.us_icp.Add(CpuUs() - t0);
    const Pose2d icp_w = Compose(ref.pose, icp.pose);
    stats.icp_t.Add(std::hypot(icp_w.x_m - truth.x_m, icp_w.y_m - truth.y_m));
    stats.icp_r.Add(std::abs(WrapAngle(icp_w.yaw_rad - truth.yaw_rad)));
    return fix;
  }

  // Fused: odometry prior at the guess, camera and laser updates.
  void Fuse(const Pose2d& truth, const CameraFix& cam, const LaserFix& laser) {
    const double t0 = CpuUs();
    algorithms::PoseEkf ekf;
    ekf.Reset(laser.guess, Eigen::Vector3d(0.09, 0.09, 0.09).asDiagonal());
    if (cam.local.ok) {
      ekf.UpdatePose({cam.local.x_m, cam.local.y_m, cam.yaw_rad},
                     Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.05 * 0.05).asDiagonal());
    }
    if (laser.match.ok) {
      // The match's covariance, rotated into the world frame, floored at 1 cm / 0.005 rad.
      Eigen::Matrix3d r =
          algorithms::CovarianceInParentFrame(laser.match.covariance, laser.ref->pose.yaw_rad);
      r += Eigen::Vector3d(1e-4, 1e-4, 2.5e-5).asDiagonal();
      ekf.UpdatePose(laser.pose, r);
    }
    stats.us_ekf.Add(CpuUs() - t0);
    stats.fused_t.Add(std::hypot(ekf.pose().x_m - truth.x_m, ekf.pose().y_m - truth.y_m));
    stats.fused_r.Add(std::abs(WrapAngle(ekf.pose().yaw_rad - truth.yaw_rad)));
  }

  // A test pose at `fraction` of the way from node a to node b, moved sideways by up to 5 cm and
  // turned by up to 0.3 rad from a's heading (false: inside an obstacle).
  bool TestPose(const Pose2d& a, const Pose2d& b, double fraction, Pose2d* truth) {
    const double side = rng.Uniform(-0.05, 0.05);
    const double yaw = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
    *truth = {a.x_m + fraction * (b.x_m - a.x_m) - side * std::sin(yaw),
              a.y_m + fraction * (b.y_m - a.y_m) + side * std::cos(yaw),
              WrapAngle(a.yaw_rad + rng.Uniform(-0.3, 0.3))};
    return !world.grid.DiskOverlaps(truth->x_m, truth->y_m, args.config.robot.radius_m);
  }

  void Measure(const Pose2d& truth) {
    ++stats.tests;
    const CameraFix cam = Camera(truth);
    const LaserFix laser = Laser(truth, args.map.empty() ? cam.ref : nullptr);
    Fuse(truth, cam, laser);
  }
};

// The nodes of a saved map in the world (by its world origin) and its edges as node pairs.
bool LoadMapNodes(const std::string& path, algorithms::ReferenceMap* nodes,
                  std::vector<std::pair<size_t, size_t>>* edges) {
  algorithms::TopoMap topo;
  if (exec::Status s = mapfile::ReadMapFile(path, &topo); !s.ok()) {
    spdlog::error("{}", s.message());
    return false;
  }
  if (!topo.has_world_origin) {
    spdlog::error("{}: the map has no world origin (not from a simulated run)", path);
    return false;
  }
  *nodes = mapfile::ReferenceMapFrom(topo);
  for (size_t i = 0; i < nodes->size(); ++i) {
    if (topo.nodes[i].descriptor.size() != mapfile::kDfcValues) {
      spdlog::error("{}: node {} has no appearance descriptor (explored without the camera)", path,
                    i);
      return false;
    }
    (*nodes)[i].pose = Compose(topo.world_origin, (*nodes)[i].pose);
  }
  for (const algorithms::TopoEdge& e : topo.edges) edges->emplace_back(e.from, e.to);
  return true;
}

nlohmann::json LocJson(const BenchLocArgs& args, const hal::sim::Scenario& scenario,
                       const hal::sim::World& world, size_t nodes, const LocStats& st) {
  const auto stage = [](const Series& s) {
    return nlohmann::json{{"cpu_us_p50", s.Q(0.5)}, {"cpu_us_p99", s.Q(0.99)}};
  };
  return {
      {"scenario", scenario.source},
      {"world", world.source},
      {"reference_nodes", args.map.empty() ? "survey at known poses" : "map " + args.map},
      {"nodes", nodes},
      {"node_spacing_m", args.spacing_m},
      {"test_poses", st.tests},
      {"perturb_m", args.perturb_m},
      {"perturb_rad", args.perturb_rad},
      {"seed", args.seed},
      {"guess_error_m_mean", st.guess_t.Mean()},
      {"camera",
       {{"complete_interpolation_error_m_mean", st.cam_complete.Mean()},
        {"local_interpolation_error_m_mean", st.cam_local.Mean()},
        {"heading_error_rad_mean", st.cam_heading.Mean()},
        {"thesis", {{"complete_m", 0.0854}, {"local_m", 0.0342}}}}},
      {"laser",
       {{"ok_rate", st.tests > 0 ? static_cast<double>(st.laser_ok) / st.tests : 0.0},
        {"error_m_mean", st.laser_t.Mean()},
        {"error_rad_mean", st.laser_r.Mean()},
        {"error_m_median", st.laser_t.Q(0.5)},
        {"error_rad_median", st.laser_r.Q(0.5)},
        {"error_rad_max", st.laser_r.Q(1.0)},
        {"thesis", {{"final_error", 0.11}, {"cpu_s", 0.116}}}}},
      {"pcl_icp", {{"error_m_mean", st.icp_t.Mean()}, {"error_rad_mean", st.icp_r.Mean()}}},
      {"fused",
       {{"error_m_mean", st.fused_t.Mean()},
        {"error_rad_mean", st.fused_r.Mean()},
        {"thesis", {{"m", 0.0272}, {"rad", 0.0184}}}}},
      {"stages",
       {{"dfc_and_descriptor", stage(st.us_dfc)},
        {"local_interpolation", stage(st.us_interp)},
        {"dfc_heading", stage(st.us_heading)},
        {"laser_correction", stage(st.us_laser)},
        {"pcl_icp", stage(st.us_icp)},
        {"ekf_updates", stage(st.us_ekf)}}},
  };
}

}  // namespace

int BenchLoc(const BenchLocArgs& args, nlohmann::json* out) {
  SimArgs probe;
  probe.config = args.config;
  probe.scenario_path = args.scenario;
  probe.world_path = args.world;
  hal::sim::Scenario scenario;
  hal::sim::World world;
  if ((args.scenario.empty() && args.world.empty()) || (args.map.empty() && !args.world.empty())) {
    spdlog::error(
        "bench loc: give --scenario S (its tour carries the nodes), or --map M with "
        "--world W or --scenario S");
    return 2;
  }
  if (!args.map.empty()) {
    // The map's nodes: the scenario (or --world) only gives the world.
    if (exec::Status s = PrepareSimWorld(probe, &scenario, &world); !s.ok()) {
      spdlog::error("{}", s.message());
      return 2;
    }
  } else if (!ProbeSimWorld(probe, "the tour needs goals", &scenario, &world)) {
    return 2;
  }
  // Reference nodes: the saved map's, or along the tour at known poses as the thesis's protocol
  // has them.
  algorithms::ReferenceMap nodes;
  std::vector<std::pair<size_t, size_t>> edges;
  if (!args.map.empty()) {
    if (!LoadMapNodes(args.map, &nodes, &edges)) return 2;
  } else {
    nodes = SurveyReferenceMap(world.grid, scenario, args.spacing_m, args.config.robot.radius_m,
                               args.seed);
    for (size_t k = 0; k + 1 < nodes.size(); ++k) {
      const Pose2d& a = nodes[k].pose;
      const Pose2d& b = nodes[k + 1].pose;
      if (std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) <= 1.5 * args.spacing_m)
        edges.emplace_back(k, k + 1);
    }
  }
  if (nodes.size() < 3) {
    spdlog::error("{}: too few reference nodes ({})", args.map.empty() ? scenario.source : args.map,
                  nodes.size());
    return 2;
  }
  LocBench bench(args, world, nodes);
  // Survey: one test pose halfway between consecutive nodes; a map: three along each edge.
  const std::vector<double> fractions =
      args.map.empty() ? std::vector<double>{0.5} : std::vector<double>{0.25, 0.5, 0.75};
  for (const auto& [a, b] : edges) {
    for (double f : fractions) {
      Pose2d truth;
      if (bench.TestPose(nodes[a].pose, nodes[b].pose, f, &truth)) bench.Measure(truth);
    }
  }
  *out = LocJson(args, scenario, world, nodes.size(), bench.stats);
  return 0;
}

}  // namespace toponav::app::bench
