#include "exec/app/bench/bench_loc.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "algorithms/localization/appearance.h"
#include "algorithms/localization/pose_ekf.h"
#include "algorithms/localization/scan_matcher.h"
#include "exec/app/bench/pcl_icp.h"
#include "exec/app/bench/sample_stats.h"
#include "exec/app/session/reference_survey.h"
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

}  // namespace

int BenchLoc(const BenchLocArgs& args, nlohmann::json* out) {
  SimArgs probe;
  probe.config = args.config;
  probe.scenario_path = args.scenario;
  hal::sim::Scenario scenario;
  hal::sim::World world;
  if (exec::Status s = PrepareSimWorld(probe, &scenario, &world); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  if (scenario.goals.empty()) {
    spdlog::error("{}: the tour needs goals", scenario.source);
    return 2;
  }
  // Reference nodes along the tour: the survey the stack's localization uses.
  const algorithms::ReferenceMap nodes = SurveyReferenceMap(world.grid, scenario, args.spacing_m,
                                                            args.config.robot.radius_m, args.seed);
  if (nodes.size() < 3) {
    spdlog::error("{}: the tour is too short for reference nodes", scenario.source);
    return 2;
  }
  std::vector<algorithms::AppearanceNode> appearance;
  for (const algorithms::ReferenceNode& n : nodes) appearance.push_back({n.pose, n.descriptor});
  // Test poses, their scans and panoramas from generators of their own.
  exec::Rng rng(args.seed + 1);
  hal::sim::SimCamera camera(hal::sim::SimCameraParams{}, args.seed + 1);
  algorithms::DfcComputer dfc(hal::Panorama::kWidth, hal::Panorama::kHeight);
  auto pano = std::make_unique<hal::Panorama>();
  Series cam_complete, cam_local, cam_heading, laser_t, laser_r, icp_t, icp_r, fused_t, fused_r,
      guess_t;
  Series us_dfc, us_interp, us_heading, us_laser, us_icp, us_ekf;
  int laser_ok = 0, tests = 0;
  algorithms::ScanMatcher matcher;
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const Pose2d& a = nodes[k].pose;
    const Pose2d& b = nodes[k + 1].pose;
    if (std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) > 1.5 * args.spacing_m) continue;
    const double side = rng.Uniform(-0.05, 0.05);
    const double yaw = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
    const Pose2d truth{0.5 * (a.x_m + b.x_m) - side * std::sin(yaw),
                       0.5 * (a.y_m + b.y_m) + side * std::cos(yaw),
                       WrapAngle(a.yaw_rad + rng.Uniform(-0.3, 0.3))};
    if (world.grid.DiskOverlaps(truth.x_m, truth.y_m, args.config.robot.radius_m)) continue;
    ++tests;
    double t0 = CpuUs();
    camera.Render(world.grid, truth.x_m, truth.y_m, truth.yaw_rad, pano.get());
    algorithms::Dfc here;
    dfc.Compute(pano->gray, hal::Panorama::kWidth, hal::Panorama::kHeight, &here);
    const algorithms::AppearanceDescriptor desc = algorithms::Describe(here);
    us_dfc.Add(CpuUs() - t0);
    // Camera position.
    t0 = CpuUs();
    const algorithms::InterpolationResult local = algorithms::LocalInterpolation(appearance, desc);
    us_interp.Add(CpuUs() - t0);
    const algorithms::InterpolationResult complete =
        algorithms::CompleteInterpolation(appearance, desc);
    cam_local.Add(std::hypot(local.x_m - truth.x_m, local.y_m - truth.y_m));
    cam_complete.Add(std::hypot(complete.x_m - truth.x_m, complete.y_m - truth.y_m));
    // Camera heading against k*.
    const algorithms::ReferenceNode& ref = nodes[static_cast<size_t>(std::max(0, local.best_node))];
    t0 = CpuUs();
    const double cam_yaw =
        WrapAngle(ref.pose.yaw_rad + algorithms::HeadingDifference(ref.dfc, here));
    us_heading.Add(CpuUs() - t0);
    cam_heading.Add(std::abs(WrapAngle(cam_yaw - truth.yaw_rad)));
    // Laser against k*, from a perturbed guess.
    std::vector<double> scan_x, scan_y;
    SimulatedScan(world.grid, truth, &rng, &scan_x, &scan_y);
    const Pose2d rel_truth = Between(ref.pose, truth);
    const double dir = rng.Uniform(0.0, 2.0 * M_PI);
    const Pose2d rel_guess{
        rel_truth.x_m + args.perturb_m * std::cos(dir),
        rel_truth.y_m + args.perturb_m * std::sin(dir),
        WrapAngle(rel_truth.yaw_rad + (rng.Uniform() < 0.5 ? -1 : 1) * args.perturb_rad)};
    const Pose2d guess = Compose(ref.pose, rel_guess);
    guess_t.Add(std::hypot(guess.x_m - truth.x_m, guess.y_m - truth.y_m));
    t0 = CpuUs();
    matcher.SetReference(ref.xs, ref.ys);
    matcher.SetCurrent(scan_x, scan_y);
    const algorithms::MatchResult m = matcher.Match(rel_guess);
    us_laser.Add(CpuUs() - t0);
    const Pose2d laser = Compose(ref.pose, m.pose);
    laser_ok += m.ok ? 1 : 0;
    laser_t.Add(std::hypot(laser.x_m - truth.x_m, laser.y_m - truth.y_m));
    laser_r.Add(std::abs(WrapAngle(laser.yaw_rad - truth.yaw_rad)));
    t0 = CpuUs();
    const IcpResult icp = PclIcp(ref.xs, ref.ys, scan_x, scan_y, rel_guess);
    us_icp.Add(CpuUs() - t0);
    const Pose2d icp_w = Compose(ref.pose, icp.pose);
    icp_t.Add(std::hypot(icp_w.x_m - truth.x_m, icp_w.y_m - truth.y_m));
    icp_r.Add(std::abs(WrapAngle(icp_w.yaw_rad - truth.yaw_rad)));
    // Fused: odometry prior at the guess, camera and laser updates.
    t0 = CpuUs();
    algorithms::PoseEkf ekf;
    ekf.Reset(guess, Eigen::Vector3d(0.09, 0.09, 0.09).asDiagonal());
    if (local.ok) {
      ekf.UpdatePose({local.x_m, local.y_m, cam_yaw},
                     Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.05 * 0.05).asDiagonal());
    }
    if (m.ok) {
      // The match's covariance, rotated into the world frame, floored at 1 cm / 0.005 rad.
      Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
      rot.topLeftCorner<2, 2>() << std::cos(ref.pose.yaw_rad), -std::sin(ref.pose.yaw_rad),
          std::sin(ref.pose.yaw_rad), std::cos(ref.pose.yaw_rad);
      Eigen::Matrix3d r = rot * m.covariance * rot.transpose();
      r += Eigen::Vector3d(1e-4, 1e-4, 2.5e-5).asDiagonal();
      ekf.UpdatePose(laser, r);
    }
    us_ekf.Add(CpuUs() - t0);
    fused_t.Add(std::hypot(ekf.pose().x_m - truth.x_m, ekf.pose().y_m - truth.y_m));
    fused_r.Add(std::abs(WrapAngle(ekf.pose().yaw_rad - truth.yaw_rad)));
  }
  const auto stage = [](const Series& s) {
    return nlohmann::json{{"cpu_us_p50", s.Q(0.5)}, {"cpu_us_p99", s.Q(0.99)}};
  };
  *out = {
      {"scenario", scenario.source},
      {"world", world.source},
      {"nodes", nodes.size()},
      {"node_spacing_m", args.spacing_m},
      {"test_poses", tests},
      {"perturb_m", args.perturb_m},
      {"perturb_rad", args.perturb_rad},
      {"seed", args.seed},
      {"guess_error_m_mean", guess_t.Mean()},
      {"camera",
       {{"complete_interpolation_error_m_mean", cam_complete.Mean()},
        {"local_interpolation_error_m_mean", cam_local.Mean()},
        {"heading_error_rad_mean", cam_heading.Mean()},
        {"thesis", {{"complete_m", 0.0854}, {"local_m", 0.0342}}}}},
      {"laser",
       {{"ok_rate", tests > 0 ? static_cast<double>(laser_ok) / tests : 0.0},
        {"error_m_mean", laser_t.Mean()},
        {"error_rad_mean", laser_r.Mean()},
        {"error_m_median", laser_t.Q(0.5)},
        {"error_rad_median", laser_r.Q(0.5)},
        {"error_rad_max", laser_r.Q(1.0)},
        {"thesis", {{"final_error", 0.11}, {"cpu_s", 0.116}}}}},
      {"pcl_icp", {{"error_m_mean", icp_t.Mean()}, {"error_rad_mean", icp_r.Mean()}}},
      {"fused",
       {{"error_m_mean", fused_t.Mean()},
        {"error_rad_mean", fused_r.Mean()},
        {"thesis", {{"m", 0.0272}, {"rad", 0.0184}}}}},
      {"stages",
       {{"dfc_and_descriptor", stage(us_dfc)},
        {"local_interpolation", stage(us_interp)},
        {"dfc_heading", stage(us_heading)},
        {"laser_correction", stage(us_laser)},
        {"pcl_icp", stage(us_icp)},
        {"ekf_updates", stage(us_ekf)}}},
  };
  return 0;
}

}  // namespace toponav::app::bench
