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
  algorithms::WheelOdometryParams odo = config.odometry;
  odo.m_per_tick = 2.0 * M_PI * config.robot.wheel_radius_m / config.robot.ticks_per_rev;
  return odo;
}

algorithms::GovernorLimits GovernorLimitsFrom(const Config& config) {
  algorithms::GovernorLimits limits = config.governor;
  limits.require_laser = config.devices.lasers_enabled;
  return limits;
}

tasks::ScriptedDriveParams ScriptedDriveParamsFrom(const Config& config,
                                                   const std::vector<algorithms::Pose2d>& goals) {
  tasks::ScriptedDriveParams drive = config.drive;
  drive.waypoints = goals;
  return drive;
}

tasks::NavTaskParams NavParamsFrom(const Config& config,
                                   const std::vector<algorithms::Pose2d>& goals, DriveKind kind,
                                   const exec::TaskSpec& row) {
  tasks::NavTaskParams p = config.nav.task;
  p.controller = kind == DriveKind::kAstarDwa ? tasks::NavController::kAstarDwa
                                              : tasks::NavController::kReactive;
  p.goals = goals;
  p.guide = config.nav.guide;
  // nav.v_max_mps and nav.omega_max_radps, nav.tau_c_m and nav.tau_alpha_rad are both
  // controllers' (the keys' table is the reactive navigator's), capped by the governor's.
  algorithms::ReactiveParams& re = p.reactive;
  re.v_max_mps = std::min(re.v_max_mps, config.governor.max_speed_mps);
  re.omega_max_radps = std::min(re.omega_max_radps, config.governor.max_yaw_rate_radps);
  re.potential.robot_radius_m = config.robot.radius_m;
  algorithms::AstarDwaParams& ad = p.astar_dwa;
  ad.v_max_mps = re.v_max_mps;
  ad.omega_max_radps = re.omega_max_radps;
  ad.arrival = re.arrival;
  ad.accel_mps2 = config.governor.max_accel_mps2;
  ad.yaw_accel_radps2 = config.governor.max_yaw_accel_radps2;
  ad.control_dt_s = row.period_ms * 1e-3;
  ad.robot_radius_m = config.robot.radius_m;
  ad.governor_stop_m = config.governor.stop_distance_m;
  ad.governor_margin_m = algorithms::kFrontLateralMargin_m;
  return p;
}

algorithms::PoseEkfParams EkfParamsFrom(const Config& config) { return config.localization.ekf; }

tasks::GuideTaskParams GuideParamsFrom(const Config& config) {
  tasks::GuideTaskParams p = config.nav.guide_task;
  // As the potential keeps.
  p.grid.block_radius_m = config.robot.radius_m + config.nav.task.reactive.potential.margin_m;
  p.grid.max_points = tasks::GuideMsg::kMaxPoints;
  return p;
}

tasks::ExploreTaskParams ExploreParamsFrom(const Config& config) {
  const ExploreConfig& e = config.explore;
  tasks::ExploreTaskParams p = e.task;
  // explore.bins, explore.timeout_s and explore.max_nodes are the vantage points' keys, and
  // the frontier peer's and the node graph's too; the laser's range is everyone's.
  algorithms::VantageParams& v = p.vantage;
  v.bubble.max_range_m = e.tau_max_m;
  v.views.robot_radius_m = config.robot.radius_m;
  v.local.robot_radius_m = config.robot.radius_m;
  algorithms::FrontierParams& f = p.frontier;
  f.bubble = v.bubble;
  f.planner_period_s = 1.0 / e.planner_frequency_hz;
  f.no_progress_s = v.no_progress_s;
  p.map.max_nodes = v.max_bases;
  p.scan_timeout_s = config.governor.laser_timeout_s;
  p.max_range_m = e.tau_max_m;
  p.places = PlacesParamsFrom(config);
  return p;
}

PlacesParams PlacesParamsFrom(const Config& config) {
  PlacesParams p = config.places.learner;
  p.detect_features.max_range_m = config.explore.tau_max_m;
  p.memory_features.max_range_m = config.explore.tau_max_m;
  p.detector.dims = algorithms::PlaceFeatureDims(p.detect_features);
  p.memory.dims = algorithms::PlaceFeatureDims(p.memory_features);
  p.detector.payload_dims = p.memory.dims;  // the detector averages the memory's features per place
  p.boundary.connectivity.max_range_m = config.explore.tau_max_m;
  return p;
}

}  // namespace toponav::app
