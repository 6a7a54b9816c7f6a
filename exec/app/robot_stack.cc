#include "exec/app/robot_stack.h"

#include <spdlog/spdlog.h>

#include <cmath>

#include "tasks/base/base_rx_task.h"
#include "tasks/base/base_tx_task.h"
#include "tasks/camera/camera_task.h"
#include "tasks/drive/scripted_drive_task.h"
#include "tasks/laser/laser_task.h"
#include "tasks/monitor/monitor_task.h"
#include "tasks/safety/safety_task.h"

namespace toponav::app {

using exec::Criticality;
using exec::OverloadPolicy;

DriveKind DriveKindFor(const Config& config, size_t goals) {
  if (goals == 0 || !config.devices.lasers_enabled || config.nav.controller == "scripted") {
    return DriveKind::kScripted;
  }
  return config.nav.controller == "astar-dwa" ? DriveKind::kAstarDwa : DriveKind::kReactive;
}

std::vector<exec::TaskSpec> DefaultTaskTable(bool with_lasers, bool with_camera, DriveKind drive,
                                             bool with_localization) {
  // name, period_ms, offset_ms, budget_us, criticality, overload policy
  std::vector<exec::TaskSpec> table = {
      {"base_rx", 20, 0, 400, Criticality::kCritical, OverloadPolicy::kRunLate},
      {"laser", 20, 0, 1500, Criticality::kCritical, OverloadPolicy::kRunLate},
      {"drive", 100, 20, 300, Criticality::kNormal, OverloadPolicy::kSkipNext},
      {"safety", 20, 0, 200, Criticality::kCritical, OverloadPolicy::kRunLate},
      {"monitor", 1000, 40, 300, Criticality::kBackground, OverloadPolicy::kSkipNext},
      {"base_tx", 20, 0, 300, Criticality::kCritical, OverloadPolicy::kRunLate},
  };
  // The controllers run at 25 Hz. A* + DWA replans on the whole grid, hence its budget.
  if (drive == DriveKind::kReactive)
    table[2] = {"drive", 40, 20, 1000, Criticality::kNormal, OverloadPolicy::kSkipNext};
  if (drive == DriveKind::kAstarDwa)
    table[2] = {"drive", 40, 20, 12000, Criticality::kNormal, OverloadPolicy::kSkipNext};
  if (with_camera) {
    table.insert(table.begin() + 2,
                 {"camera", 100, 60, 500, Criticality::kNormal, OverloadPolicy::kSkipNext});
  }
  if (with_localization && with_lasers) {
    // After the sensors, before the drive row. They work only in frames with new data.
    auto at = table.begin() + (with_camera ? 3 : 2);
    at = table.insert(at,
                      {"laser_loc", 20, 0, 3000, Criticality::kNormal, OverloadPolicy::kSkipNext}) +
         1;
    if (with_camera) {
      at = table.insert(
               at, {"camera_loc", 20, 0, 2500, Criticality::kNormal, OverloadPolicy::kSkipNext}) +
           1;
    }
    table.insert(at, {"ekf", 20, 0, 100, Criticality::kNormal, OverloadPolicy::kRunLate});
  }
  if (!with_lasers) table.erase(table.begin() + 1);
  return table;
}

size_t RobotStack::waypoints_reached() const {
  if (nav_ != nullptr) return nav_->arrived();
  return drive_ == nullptr ? 0 : drive_->waypoints_reached();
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
  ad.arrival = arrival;
  return p;
}

exec::ExecutiveOptions ExecutiveOptionsFrom(const Config& config) {
  exec::ExecutiveOptions o;
  o.frame_ms = config.executive.frame_ms;
  o.budget_margin = config.executive.budget_margin;
  o.seed = config.executive.seed;
  return o;
}

exec::Status RobotStack::Build(const Config& config, const DevicePorts& ports,
                               const std::vector<algorithms::Pose2d>& waypoints,
                               exec::Executive* executive) {
  const bool lasers = config.devices.lasers_enabled;
  const bool camera = config.devices.camera_enabled;
  const DriveKind kind = DriveKindFor(config, waypoints.size());
  // Localization needs the lasers and a reference map: in simulation a scenario with goals gives
  // one; on the robot there is no map source yet, so it stays off there (said once).
  const bool localization =
      config.localization.enabled && lasers && map_ != nullptr && !map_->empty();
  if (config.localization.enabled && !localization) {
    spdlog::warn("{}: localization.enabled, but {}: localization is off", config.source,
                 lasers ? "there is no reference map" : "the lasers are disabled");
  }
  std::vector<exec::TaskSpec> table = DefaultTaskTable(lasers, camera, kind, localization);
  const bool route = localization && has_route_ && kind != DriveKind::kScripted;
  if (route) {
    std::vector<algorithms::Pose2d> nodes;
    for (const algorithms::ReferenceNode& n : *map_) nodes.push_back(n.pose);
    planner_ = std::make_unique<algorithms::RoutePlanner>(nodes, 0.3);
    for (size_t i = 0; i < table.size(); ++i) {
      if (table[i].name != "drive") continue;
      table.insert(table.begin() + static_cast<std::ptrdiff_t>(i),
                   {"planner", 1000, 60, 2000, Criticality::kNormal, OverloadPolicy::kSkipNext});
      break;
    }
  } else if (has_route_) {
    spdlog::warn("{}: a route needs localization and a navigation controller: not routing",
                 config.source);
  }
  if (camera && ports.camera == nullptr) {
    return exec::Status::Error("the camera is enabled but no camera stream was given");
  }
  if (camera) camera_ = std::make_unique<hal::camera::StreamCamera>(ports.camera);
  if (exec::Status s = ApplyTaskOverrides(config, &table); !s.ok()) return s;
  if (lasers && (ports.laser_front == nullptr || ports.laser_rear == nullptr)) {
    return exec::Status::Error("lasers are enabled but no laser port was given");
  }

  base_ = std::make_unique<hal::kobuki::KobukiBase>(ports.base);
  if (lasers) {
    // Polled every frame: 50 polls without a reply = 1 s before the handshake restarts.
    const RobotConfig& rc = config.robot;
    front_ = std::make_unique<hal::urg::UrgLaser>(ports.laser_front, 50, rc.laser_front_x_m,
                                                  rc.laser_front_y_m, rc.laser_front_yaw_rad);
    rear_ = std::make_unique<hal::urg::UrgLaser>(ports.laser_rear, 50, rc.laser_rear_x_m,
                                                 rc.laser_rear_y_m, rc.laser_rear_yaw_rad);
  }
  const RobotConfig& r = config.robot;
  algorithms::WheelOdometryParams odo;
  odo.wheel_base_m = r.wheel_base_m;
  odo.m_per_tick = 2.0 * M_PI * r.wheel_radius_m / r.ticks_per_rev;
  odo.use_gyro_heading = r.use_gyro_heading;

  algorithms::GovernorLimits limits;
  limits.max_speed_mps = r.max_speed_mps;
  limits.max_yaw_rate_radps = r.max_yaw_rate_radps;
  limits.max_accel_mps2 = r.max_accel_mps2;
  limits.max_yaw_accel_radps2 = r.max_yaw_accel_radps2;
  limits.cmd_timeout_s = config.safety.cmd_timeout_s;
  limits.base_timeout_s = config.safety.base_timeout_s;
  limits.laser_timeout_s = config.safety.laser_timeout_s;
  limits.stop_distance_m = config.safety.stop_distance_m;
  limits.require_laser = lasers;

  tasks::LaserTaskParams laser;
  laser.stale_after_s = config.safety.laser_timeout_s;

  tasks::ScriptedDriveParams drive;
  drive.speed_mps = config.drive.speed_mps;
  drive.yaw_rate_radps = config.drive.yaw_rate_radps;
  drive.straight_s = config.drive.straight_s;
  drive.waypoints = waypoints;

  for (const exec::TaskSpec& spec : table) {
    std::unique_ptr<exec::Task> task;
    if (spec.name == "base_rx") task = std::make_unique<tasks::BaseRxTask>(base_.get(), odo);
    if (spec.name == "laser") {
      task = std::make_unique<tasks::LaserTask>(front_.get(), rear_.get(), laser);
    }
    if (spec.name == "drive" && kind != DriveKind::kScripted) {
      tasks::NavTaskParams np = NavParamsFrom(config, waypoints, kind, spec);
      np.route_input = route;
      if (localization) {
        // Drive on the localized map pose: the goals go from the odom frame (which starts at
        // the start pose) to the map frame.
        np.use_map_pose = true;
        np.origin = map_start_;
        for (algorithms::Pose2d& g : np.goals) g = algorithms::Compose(map_start_, g);
      }
      auto n = std::make_unique<tasks::NavTask>(np);
      nav_ = n.get();
      task = std::move(n);
    } else if (spec.name == "drive") {
      auto d = std::make_unique<tasks::ScriptedDriveTask>(drive);
      drive_ = d.get();
      task = std::move(d);
    }
    if (spec.name == "safety") {
      task =
          std::make_unique<tasks::SafetyTask>(limits, config.executive.frame_ms * 1e-3, r.radius_m);
    }
    if (spec.name == "camera") task = std::make_unique<tasks::CameraTask>(camera_.get());
    if (spec.name == "laser_loc") {
      task = std::make_unique<tasks::LaserLocTask>(map_, config.localization.laser_every);
    }
    if (spec.name == "camera_loc") {
      task = std::make_unique<tasks::CameraLocTask>(map_, config.localization.camera_every_frames);
    }
    if (spec.name == "planner") {
      task = std::make_unique<tasks::PlannerTask>(planner_.get(), route_goal_);
    }
    if (spec.name == "ekf") {
      task = std::make_unique<tasks::EkfTask>(map_start_, config.executive.frame_ms * 1e-3);
    }
    if (spec.name == "monitor") task = std::make_unique<tasks::MonitorTask>();
    if (spec.name == "base_tx") task = std::make_unique<tasks::BaseTxTask>(base_.get());
    executive->AddTask(spec, task.get());
    tasks_.push_back(std::move(task));
  }
  return exec::Status::Ok();
}

}  // namespace toponav::app
