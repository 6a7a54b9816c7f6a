#include "exec/app/stack/task_params.h"

#include "algorithms/safety/velocity_governor.h"

#include <algorithm>
#include <cmath>

namespace toponav::app {

exec::ExecutiveOptions ExecutiveOptionsFrom(const Config& config) {
  exec::ExecutiveOptions o;
  o.frame_ms = config.executive.frame_ms;
  o.budget_margin = config.executive.budget_margin;
  o.seed = config.executive.seed;
  return o;
}

algorithms::WheelOdometryParams OdometryParamsFrom(const Config& config) {
  const RobotConfig& r = config.robot;
  algorithms::WheelOdometryParams odo;
  odo.wheel_base_m = r.wheel_base_m;
  odo.m_per_tick = 2.0 * M_PI * r.wheel_radius_m / r.ticks_per_rev;
  odo.use_gyro_heading = r.use_gyro_heading;
  odo.gyro_bias_tau_s = r.gyro_bias_tau_s;
  return odo;
}

algorithms::GovernorLimits GovernorLimitsFrom(const Config& config) {
  const RobotConfig& r = config.robot;
  algorithms::GovernorLimits limits;
  limits.max_speed_mps = r.max_speed_mps;
  limits.max_yaw_rate_radps = r.max_yaw_rate_radps;
  limits.max_accel_mps2 = r.max_accel_mps2;
  limits.max_yaw_accel_radps2 = r.max_yaw_accel_radps2;
  limits.cmd_timeout_s = config.safety.cmd_timeout_s;
  limits.base_timeout_s = config.safety.base_timeout_s;
  limits.laser_timeout_s = config.safety.laser_timeout_s;
  limits.stop_distance_m = config.safety.stop_distance_m;
  limits.require_laser = config.devices.lasers_enabled;
  return limits;
}

tasks::ScriptedDriveParams ScriptedDriveParamsFrom(const Config& config,
                                                   const std::vector<algorithms::Pose2d>& goals) {
  tasks::ScriptedDriveParams drive;
  drive.speed_mps = config.drive.speed_mps;
  drive.yaw_rate_radps = config.drive.yaw_rate_radps;
  drive.straight_s = config.drive.straight_s;
  drive.waypoints = goals;
  return drive;
}

tasks::NavTaskParams NavParamsFrom(const Config& config,
                                   const std::vector<algorithms::Pose2d>& goals, DriveKind kind,
                                   const exec::TaskSpec& row) {
  const NavConfig& n = config.nav;
  const RobotConfig& r = config.robot;
  tasks::NavTaskParams p;
  p.controller = kind == DriveKind::kAstarDwa ? tasks::NavController::kAstarDwa
                                              : tasks::NavController::kReactive;
  p.goals = goals;
  p.progress_timeout_s = n.progress_timeout_s;
  p.blocked_timeout_s = n.blocked_timeout_s;
  algorithms::ArrivalParams arrival;
  arrival.tau_c_m = n.tau_c_m;
  arrival.tau_alpha_rad = n.tau_alpha_rad;
  const double v_max = std::min(n.v_max_mps, r.max_speed_mps);
  const double w_max = std::min(n.omega_max_radps, r.max_yaw_rate_radps);
  algorithms::ReactiveParams& re = p.reactive;
  re.v_max_mps = v_max;
  re.omega_max_radps = w_max;
  re.slow_radius_m = n.slow_radius_m;
  re.arrival = arrival;
  re.covering.tau_d = n.tau_d;
  re.covering.rho_max_m = n.rho_max_m;
  re.potential.k = n.k;
  re.potential.eta1 = n.eta1;
  re.potential.eta2 = n.eta2;
  re.potential.robot_radius_m = r.radius_m;
  re.potential.margin_m = n.margin_m;
  re.potential.influence_m = n.influence_m;
  re.delta_p_m = n.delta_p_m;
  re.imagine_steps = n.imagine_steps;
  re.memory_horizon_s = n.memory_horizon_s;
  algorithms::AstarDwaParams& ad = p.astar_dwa;
  ad.v_max_mps = v_max;
  ad.omega_max_radps = w_max;
  ad.accel_mps2 = r.max_accel_mps2;
  ad.yaw_accel_radps2 = r.max_yaw_accel_radps2;
  ad.control_dt_s = row.period_ms * 1e-3;
  ad.robot_radius_m = r.radius_m;
  ad.tau_b = n.tau_b;
  ad.vx_samples = n.vx_samples;
  ad.vth_samples = n.vth_samples;
  ad.sim_time_s = n.sim_time_s;
  ad.path_bias = n.path_bias;
  ad.goal_bias = n.goal_bias;
  ad.costmap.size_m = n.costmap_size_m;
  ad.respect_governor = n.dwa_respects_governor;
  ad.defer_plan = n.astar_on_worker;
  ad.governor_stop_m = config.safety.stop_distance_m;
  ad.governor_margin_m = algorithms::kFrontLateralMargin_m;
  ad.arrival = arrival;
  p.guide = n.guide;
  return p;
}

algorithms::PoseEkfParams EkfParamsFrom(const Config& config) {
  const LocalizationConfig& l = config.localization;
  algorithms::PoseEkfParams p;
  p.q_xy_per_m = l.ekf_q_xy_per_m;
  p.q_xy_per_s = l.ekf_q_xy_per_s;
  p.q_yaw_per_rad = l.ekf_q_yaw_per_rad;
  p.q_yaw_per_s = l.ekf_q_yaw_per_s;
  p.gate_chi2 = l.ekf_gate_chi2;
  p.reacquire_after = l.ekf_reacquire_after;
  return p;
}

tasks::GuideTaskParams GuideParamsFrom(const Config& config) {
  const NavConfig& n = config.nav;
  tasks::GuideTaskParams p;
  p.grid.size_m = n.guide_size_m;
  p.grid.cell_m = n.guide_cell_m;
  p.grid.block_radius_m = config.robot.radius_m + config.nav.margin_m;  // as the potential keeps
  p.grid.max_expansions = n.guide_expansions;
  p.grid.max_points = tasks::GuideMsg::kMaxPoints;
  p.replan_s = n.guide_replan_s;
  return p;
}

}  // namespace toponav::app

namespace toponav::app {

tasks::ExploreTaskParams ExploreParamsFrom(const Config& config) {
  const ExploreConfig& e = config.explore;
  constexpr double kDeg = M_PI / 180.0;
  tasks::ExploreTaskParams p;
  p.method =
      e.method == "frontier" ? tasks::ExploreMethod::kFrontier : tasks::ExploreMethod::kVantage;
  algorithms::BubbleParams bubble;
  bubble.bins = e.bins;
  bubble.max_range_m = e.tau_max_m;
  algorithms::VantageParams& v = p.vantage;
  v.bubble = bubble;
  v.views.robot_radius_m = config.robot.radius_m;
  v.views.tau_d_rad = e.tau_d_deg * kDeg;
  v.local.eps_minus_rad = e.eps_minus_deg * kDeg;
  v.local.eps_plus_rad = e.eps_plus_deg * kDeg;
  v.local.tau_s_m = e.tau_s_m;
  v.local.tau_p_m = e.tau_p_m;
  v.local.tau_l_rad = e.tau_l_deg * kDeg;
  v.local.tau_u_rad = e.tau_u_deg * kDeg;
  v.local.robot_radius_m = config.robot.radius_m;
  v.local.min_utility_m = e.min_utility_m;
  v.local.short_step_m = e.short_step_m;
  v.min_move_m = e.min_move_m;
  v.settle_s = e.settle_s;
  v.no_progress_s = e.timeout_s;
  v.max_bases = static_cast<size_t>(e.max_nodes);
  algorithms::FrontierParams& f = p.frontier;
  f.bubble = bubble;
  f.grid_side_m = e.grid_size_m;
  f.cell_m = e.grid_cell_m;
  f.potential_scale = e.potential_scale;
  f.gain_scale = e.gain_scale;
  f.min_frontier_size_m = e.min_frontier_size_m;
  f.progress_timeout_s = e.progress_timeout_s;
  f.planner_period_s = 1.0 / e.planner_frequency_hz;
  f.source_scaling = e.source_scaling;
  f.no_progress_s = e.timeout_s;
  p.map.max_nodes = static_cast<size_t>(e.max_nodes);
  p.map.pose_graph = e.pose_graph;
  p.map.loop_candidates = static_cast<size_t>(e.loop_candidates);
  p.map.near_m = e.loop_near_m;
  p.map.match.degenerate_info = e.match_degenerate_info;
  p.fault_timeout_s = e.fault_timeout_s;
  p.scan_timeout_s = config.safety.laser_timeout_s;
  return p;
}

PlacesParams PlacesParamsFrom(const Config& config) {
  const PlacesConfig& pc = config.places;
  PlacesParams p;
  p.detect_features.harmonics = pc.harmonics;
  p.detect_features.w_camera = pc.w_camera;
  p.detect_features.w_laser = pc.w_laser;
  p.detect_features.max_range_m = config.explore.tau_max_m;
  // The place memory's features: richer than detection's (a place is told from the others by
  // how it looks; its start, by a cue that holds still within it).
  p.memory_features = p.detect_features;
  p.memory_features.harmonics = pc.memory_harmonics;
  p.memory_features.w_laser = pc.memory_w_laser;
  algorithms::PlaceDetectorParams& d = p.detector;
  d.dims = algorithms::PlaceFeatureDims(p.detect_features);
  d.min_mean = pc.min_mean;
  d.max_mean = pc.max_mean;
  d.min_variance = pc.min_variance;
  d.tau_c = pc.tau_c;
  d.tau_m = pc.tau_m;
  d.tau_w = pc.tau_w;
  d.tau_n = pc.tau_n;
  d.tau_p = pc.tau_p;
  d.tau_gate = pc.tau_gate;
  p.memory.dims = algorithms::PlaceFeatureDims(p.memory_features);
  d.payload_dims = p.memory.dims;  // the detector averages the memory's features per place
  p.memory.tau_r = pc.tau_r;
  p.boundary.tau_v = pc.tau_v;
  p.boundary.frames = pc.tau_v_frames;
  p.boundary.confirm = pc.tau_v_confirm;
  p.boundary.w_step = pc.w_step;
  p.boundary.connectivity.max_range_m = config.explore.tau_max_m;
  p.memory.max_places = static_cast<size_t>(pc.max_places);
  return p;
}

}  // namespace toponav::app
