#include "exec/app/config/config.h"

#include <fstream>
#include <sstream>

#include "exec/app/config/config_reader.h"
#include "exec/input_file.h"

namespace toponav::app {
namespace {

void ReadTaskOverrides(ConfigReader& r, Config* c) {
  for (const std::string& name : r.MapKeys("tasks")) {
    exec::TaskSpec spec;
    spec.name = name;
    spec.period_ms = -1;  // -1: keep the built-in value
    spec.offset_ms = -1;
    spec.budget_us = -1;
    const std::string k = "tasks." + name;
    r.Int(k + ".period_ms", &spec.period_ms, 1, 600000);
    r.Int(k + ".offset_ms", &spec.offset_ms, 0, 600000);
    r.Int(k + ".budget_us", &spec.budget_us, 1, 10000000);
    std::string criticality;
    std::string overload;
    r.String(k + ".criticality", &criticality);
    r.String(k + ".overload", &overload);
    // Encode "not given" as the name being absent from the text fields below.
    spec.criticality = exec::Criticality::kNormal;
    spec.overload = exec::OverloadPolicy::kRunLate;
    if (!criticality.empty()) {
      auto parsed = exec::ParseCriticality(criticality);
      if (!parsed)
        r.Error(k + ".criticality", "must be one of critical, normal, background");
      else
        spec.criticality = *parsed;
    }
    if (!overload.empty()) {
      auto parsed = exec::ParseOverloadPolicy(overload);
      if (!parsed)
        r.Error(k + ".overload", "must be one of run_late, skip_next, degrade");
      else
        spec.overload = *parsed;
    }
    c->task_overrides[name] = spec;
    c->task_override_text[name] = {criticality, overload};
    c->task_override_where[name] = r.Where(k);
  }
}

// executive.* and record.*
void ReadExecutive(ConfigReader& r, Config* c) {
  r.Int("executive.frame_ms", &c->executive.frame_ms, 1, 1000);
  r.Double("executive.budget_margin", &c->executive.budget_margin, 0.0, 0.9);
  r.UInt64("executive.seed", &c->executive.seed);
  r.Bool("executive.realtime.sched_fifo", &c->executive.sched_fifo);
  r.Int("executive.realtime.priority", &c->executive.priority, 1, 99);
  r.Bool("executive.realtime.mlockall", &c->executive.mlockall);
  r.Int("record.chunk_kb", &c->record.chunk_kb, 1, 65536);
  r.Double("record.log_kb_per_s", &c->record.log_kb_per_s, 0.0, 1e6);
  r.Double("record.open_ended_s", &c->record.open_ended_s, 0.0, 1e7);
  r.Int("record.keep_free_mb", &c->record.keep_free_mb, 0, 1 << 20);
}

// robot.*: the base's geometry and limits, the lasers' mounts
void ReadRobot(ConfigReader& r, Config* c) {
  r.Double("robot.wheel_base_m", &c->robot.wheel_base_m, 0.05, 2.0);
  r.Double("robot.wheel_radius_m", &c->robot.wheel_radius_m, 0.005, 0.5);
  r.Double("robot.ticks_per_rev", &c->robot.ticks_per_rev, 1.0, 1e6);
  r.Double("robot.max_speed_mps", &c->robot.max_speed_mps, 0.0, 2.0);
  r.Double("robot.max_yaw_rate_radps", &c->robot.max_yaw_rate_radps, 0.0, 10.0);
  r.Double("robot.max_accel_mps2", &c->robot.max_accel_mps2, 0.01, 10.0);
  r.Double("robot.max_yaw_accel_radps2", &c->robot.max_yaw_accel_radps2, 0.01, 50.0);
  r.Bool("robot.use_gyro_heading", &c->robot.use_gyro_heading);
  r.Double("robot.gyro_bias_tau_s", &c->robot.gyro_bias_tau_s, 0.0, 1e5);
  r.Double("robot.radius_m", &c->robot.radius_m, 0.05, 1.0);
  r.Double("robot.laser_front.x_m", &c->robot.laser_front_x_m, -1.0, 1.0);
  r.Double("robot.laser_front.y_m", &c->robot.laser_front_y_m, -1.0, 1.0);
  r.Double("robot.laser_front.yaw_rad", &c->robot.laser_front_yaw_rad, -3.15, 3.15);
  r.Double("robot.laser_rear.x_m", &c->robot.laser_rear_x_m, -1.0, 1.0);
  r.Double("robot.laser_rear.y_m", &c->robot.laser_rear_y_m, -1.0, 1.0);
  r.Double("robot.laser_rear.yaw_rad", &c->robot.laser_rear_yaw_rad, -3.15, 3.15);
}

// safety.* and drive.* (the scripted drive)
void ReadSafetyAndDrive(ConfigReader& r, Config* c) {
  r.Double("safety.cmd_timeout_s", &c->safety.cmd_timeout_s, 0.02, 10.0);
  r.Double("safety.base_timeout_s", &c->safety.base_timeout_s, 0.02, 10.0);
  r.Double("safety.laser_timeout_s", &c->safety.laser_timeout_s, 0.05, 10.0);
  r.Double("safety.stop_distance_m", &c->safety.stop_distance_m, 0.0, 2.0);
  r.Double("drive.speed_mps", &c->drive.speed_mps, 0.0, 2.0);
  r.Double("drive.yaw_rate_radps", &c->drive.yaw_rate_radps, 0.0, 10.0);
  r.Double("drive.straight_s", &c->drive.straight_s, 0.1, 3600.0);
}

// nav.*: the controllers (thesis chapter 2, table 2.2)
void ReadNav(ConfigReader& r, Config* c) {
  std::string controller = ToString(c->nav.controller);
  r.String("nav.controller", &controller);
  if (std::optional<NavControllerKind> kind = ParseNavController(controller)) {
    c->nav.controller = *kind;
  } else {
    r.Error("nav.controller", "'" + controller + "' is not one of reactive, astar-dwa, scripted");
  }
  NavConfig& n = c->nav;
  r.Double("nav.v_max_mps", &n.v_max_mps, 0.01, 2.0);
  r.Double("nav.omega_max_radps", &n.omega_max_radps, 0.05, 10.0);
  r.Double("nav.tau_c_m", &n.tau_c_m, 0.01, 2.0);
  r.Double("nav.tau_alpha_rad", &n.tau_alpha_rad, 0.001, 3.2);
  r.Double("nav.slow_radius_m", &n.slow_radius_m, 0.01, 10.0);
  r.Double("nav.tau_d", &n.tau_d, 0.001, 1.0);
  r.Double("nav.rho_max_m", &n.rho_max_m, 0.02, 2.0);
  r.Double("nav.k", &n.k, 0.1, 100.0);
  r.Double("nav.eta1", &n.eta1, 0.0, 100.0);
  r.Double("nav.eta2", &n.eta2, 0.0, 100.0);
  r.Double("nav.margin_m", &n.margin_m, 0.0, 1.0);
  r.Double("nav.influence_m", &n.influence_m, 0.01, 5.0);
  r.Double("nav.delta_p_m", &n.delta_p_m, 0.0, 1.0);
  r.Int("nav.imagine_steps", &n.imagine_steps, 1, 1000);
  r.Double("nav.memory_horizon_s", &n.memory_horizon_s, 0.0, 600.0);
  r.Double("nav.progress_timeout_s", &n.progress_timeout_s, 1.0, 3600.0);
  r.Double("nav.blocked_timeout_s", &n.blocked_timeout_s, 0.1, 3600.0);
  r.Double("nav.path_bias", &n.path_bias, 0.0, 1000.0);
  r.Double("nav.goal_bias", &n.goal_bias, 0.0, 1000.0);
  r.Int("nav.vx_samples", &n.vx_samples, 1, 100);
  r.Int("nav.vth_samples", &n.vth_samples, 1, 100);
  r.Double("nav.sim_time_s", &n.sim_time_s, 0.1, 10.0);
  r.Double("nav.tau_b", &n.tau_b, 0.0, 100.0);
  r.Double("nav.costmap_size_m", &n.costmap_size_m, 2.0, 100.0);
  r.Bool("nav.dwa_respects_governor", &n.dwa_respects_governor);
  r.Bool("nav.astar_on_worker", &n.astar_on_worker);
  r.Bool("nav.guide", &n.guide);
  r.Double("nav.guide_size_m", &n.guide_size_m, 4.0, 400.0);
  r.Double("nav.guide_cell_m", &n.guide_cell_m, 0.02, 1.0);
  r.Double("nav.guide_replan_s", &n.guide_replan_s, 0.1, 60.0);
  r.Int("nav.guide_expansions", &n.guide_expansions, 100, 10000000);
  if (n.guide_size_m / n.guide_cell_m > 2000.0) {
    // 38 bytes a cell: 2000 x 2000 cells is 152 MB.
    r.Error("nav.guide_size_m", "over 2000 cells of nav.guide_cell_m a side (" +
                                    std::to_string(n.guide_size_m / n.guide_cell_m) + ")");
  }
}

// localization.* and sim.*
void ReadLocalizationAndSim(ConfigReader& r, Config* c) {
  r.Bool("localization.enabled", &c->localization.enabled);
  r.Int("localization.laser_every", &c->localization.laser_every, 1, 100);
  r.Int("localization.camera_every_frames", &c->localization.camera_every_frames, 1, 1000);
  LocalizationConfig& l = c->localization;
  r.Double("localization.give_up_s", &l.give_up_s, 0.0, 1e5);
  r.Double("localization.ekf_q_xy_per_m", &l.ekf_q_xy_per_m, 0.0, 100.0);
  r.Double("localization.ekf_q_xy_per_s", &l.ekf_q_xy_per_s, 0.0, 100.0);
  r.Double("localization.ekf_q_yaw_per_rad", &l.ekf_q_yaw_per_rad, 0.0, 100.0);
  r.Double("localization.ekf_q_yaw_per_s", &l.ekf_q_yaw_per_s, 0.0, 100.0);
  r.Double("localization.ekf_gate_chi2", &l.ekf_gate_chi2, 0.1, 1e6);
  r.Int("localization.ekf_reacquire_after", &l.ekf_reacquire_after, 0, 100000);
  r.Double("localization.match_degenerate_info", &l.match_degenerate_info, 0.0, 1e4);
  r.Double("localization.match_spacing_m", &l.match_spacing_m, 0.0, 1.0);
  r.Bool("localization.keyframes", &l.keyframes);
  r.Double("localization.keyframe_spacing_m", &l.keyframe_spacing_m, 0.1, 5.0);
  r.Int("localization.keyframes_max", &l.keyframes_max, 1, 100000);
  r.Double("sim.duration_s", &c->sim.duration_s, 0.02, 1e6);
  r.Double("sim.laser_noise_stddev_m", &c->sim.laser_noise_stddev_m, 0.0, 0.5);
  r.Double("sim.wheel_slip_stddev", &c->sim.wheel_slip_stddev, 0.0, 0.5);
  r.Double("sim.gyro_noise_stddev_dps", &c->sim.gyro_noise_stddev_dps, 0.0, 10.0);
  r.Double("sim.gyro_bias_dps", &c->sim.gyro_bias_dps, -10.0, 10.0);
}

// explore.*: exploration and its frontier peer (thesis chapter 3)
void ReadExplore(ConfigReader& r, Config* c) {
  ExploreConfig& e = c->explore;
  r.String("explore.method", &e.method);
  if (e.method != "vantage" && e.method != "frontier") {
    r.Error("explore.method", "'" + e.method + "' is not one of vantage, frontier");
  }
  r.Double("explore.tau_max_m", &e.tau_max_m, 0.5, 60.0);
  r.Int("explore.bins", &e.bins, 36, 3600);
  r.Double("explore.tau_d_deg", &e.tau_d_deg, 1.0, 180.0);
  r.Double("explore.tau_s_m", &e.tau_s_m, 0.1, 20.0);
  r.Double("explore.tau_p_m", &e.tau_p_m, 0.01, 20.0);
  if (e.tau_p_m >= e.tau_s_m) {
    r.Error("explore.tau_p_m",
            "must be below explore.tau_s_m (section 3.5.1: else no direction "
            "is feasible)");
  }
  r.Double("explore.eps_minus_deg", &e.eps_minus_deg, 0.0, 90.0);
  r.Double("explore.eps_plus_deg", &e.eps_plus_deg, 0.0, 90.0);
  if (e.eps_minus_deg > e.eps_plus_deg) {
    r.Error("explore.eps_minus_deg", "must not exceed explore.eps_plus_deg");
  }
  r.Double("explore.tau_l_deg", &e.tau_l_deg, 0.1, 180.0);
  r.Double("explore.tau_u_deg", &e.tau_u_deg, 1.0, 360.0);
  r.Double("explore.min_utility_m", &e.min_utility_m, 0.0, 1000.0);
  r.Double("explore.short_step_m", &e.short_step_m, 0.05, 20.0);
  if (e.tau_l_deg > e.tau_u_deg) r.Error("explore.tau_l_deg", "must not exceed explore.tau_u_deg");
  r.Double("explore.min_move_m", &e.min_move_m, 0.05, 20.0);
  r.Double("explore.settle_s", &e.settle_s, 0.0, 10.0);
  r.Double("explore.timeout_s", &e.timeout_s, 1.0, 1e6);
  r.Double("explore.fault_timeout_s", &e.fault_timeout_s, 0.1, 3600.0);
  r.Int("explore.max_nodes", &e.max_nodes, 1, 5000);
  r.Bool("explore.pose_graph", &e.pose_graph);
  r.Int("explore.loop_candidates", &e.loop_candidates, 0, 8);
  r.Double("explore.loop_near_m", &e.loop_near_m, 0.1, 50.0);
  r.Double("explore.match_degenerate_info", &e.match_degenerate_info, 0.0, 1e4);
  r.Double("explore.sim_duration_s", &e.sim_duration_s, 1.0, 1e6);
  r.Double("explore.potential_scale", &e.potential_scale, 0.0, 1e6);
  r.Double("explore.gain_scale", &e.gain_scale, 0.0, 1e6);
  r.Double("explore.min_frontier_size_m", &e.min_frontier_size_m, 0.0, 100.0);
  r.Double("explore.progress_timeout_s", &e.progress_timeout_s, 1.0, 3600.0);
  r.Double("explore.planner_frequency_hz", &e.planner_frequency_hz, 0.01, 50.0);
  r.Bool("explore.source_scaling", &e.source_scaling);
  r.Double("explore.grid_size_m", &e.grid_size_m, 4.0, 400.0);
  r.Double("explore.grid_cell_m", &e.grid_cell_m, 0.02, 1.0);
  if (e.grid_size_m / e.grid_cell_m > 4000.0) {
    r.Error("explore.grid_size_m", "over 4000 cells of explore.grid_cell_m a side (" +
                                       std::to_string(e.grid_size_m / e.grid_cell_m) + ")");
  }
}

// places.*: place detection and the place memory (thesis appendix D)
void ReadPlaces(ConfigReader& r, Config* c) {
  PlacesConfig& p = c->places;
  r.Double("places.min_mean", &p.min_mean, 0.0, 255.0);
  r.Double("places.max_mean", &p.max_mean, 0.0, 255.0);
  if (p.min_mean > p.max_mean) r.Error("places.min_mean", "must not exceed places.max_mean");
  r.Double("places.min_variance", &p.min_variance, 0.0, 65025.0);
  r.Double("places.tau_c", &p.tau_c, 0.0, 1e6);
  r.Double("places.tau_m", &p.tau_m, 0.0, 1e6);
  r.Int("places.tau_w", &p.tau_w, 1, 1000);
  r.Int("places.tau_n", &p.tau_n, 0, 1000);
  r.Int("places.tau_p", &p.tau_p, 1, 100000);
  r.Double("places.tau_r", &p.tau_r, 0.0, 1e6);
  r.Double("places.tau_v", &p.tau_v, 0.0, 1.0);
  r.Int("places.tau_v_frames", &p.tau_v_frames, 1, 64);
  r.Double("places.tau_v_confirm", &p.tau_v_confirm, 0.0, 1.0);
  r.Double("places.w_step", &p.w_step, 0.0, 1e3);
  r.Double("places.tau_gate", &p.tau_gate, 0.0, 1.0);
  r.Int("places.harmonics", &p.harmonics, 1, 10);
  r.Double("places.w_camera", &p.w_camera, 0.0, 1e3);
  r.Double("places.w_laser", &p.w_laser, 0.0, 1e3);
  r.Int("places.max_places", &p.max_places, 1, 100000);
  r.Int("places.memory_harmonics", &p.memory_harmonics, 1, 10);
  r.Double("places.memory_w_laser", &p.memory_w_laser, 0.0, 1e3);
  r.Double("places.frame_spacing_m", &p.frame_spacing_m, 0.05, 10.0);
  r.Int("places.max_frames", &p.max_frames, 1, 100000);
  r.Bool("places.online", &p.online);
}

// ros.*: the ROS bridge
void ReadRos(ConfigReader& r, Config* c) {
  r.Bool("ros.accept_cmd_vel", &c->ros.accept_cmd_vel);
  r.Double("ros.cmd_vel_timeout_s", &c->ros.cmd_vel_timeout_s, 0.05, 10.0);
}

// devices.*: ports and the camera
void ReadDevices(ConfigReader& r, Config* c) {
  r.String("devices.base.port", &c->devices.base_port);
  r.Bool("devices.lasers_enabled", &c->devices.lasers_enabled);
  r.String("devices.laser_front.port", &c->devices.laser_front_port);
  r.String("devices.laser_rear.port", &c->devices.laser_rear_port);
  r.Bool("devices.camera.enabled", &c->devices.camera_enabled);
  r.Int("devices.camera.index", &c->devices.camera_index, 0, 63);
  r.Double("devices.camera.center_x_px", &c->devices.camera_center_x_px, -1.0, 10000.0);
  r.Double("devices.camera.center_y_px", &c->devices.camera_center_y_px, -1.0, 10000.0);
  r.Double("devices.camera.radius_min_px", &c->devices.camera_radius_min_px, -1.0, 10000.0);
  r.Double("devices.camera.radius_max_px", &c->devices.camera_radius_max_px, -1.0, 10000.0);
}

}  // namespace

exec::Status ParseConfig(const std::string& text, const std::string& name, Config* c) {
  if (exec::Status s = exec::CheckNoNulBytes(text, name); !s.ok()) return s;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return exec::Status::Error(name + ":" + std::to_string(e.mark.line + 1) +
                               ": YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) return exec::Status::Error(name + ": the top level must be a map");
  c->source = name;
  c->text = text;
  ConfigReader r(name, root);
  try {
    ReadExecutive(r, c);
    ReadRobot(r, c);
    ReadSafetyAndDrive(r, c);
    ReadNav(r, c);
    ReadLocalizationAndSim(r, c);
    ReadExplore(r, c);
    ReadPlaces(r, c);
    ReadDevices(r, c);
    ReadRos(r, c);
    ReadTaskOverrides(r, c);
    r.ReportUnknownKeys();
  } catch (const YAML::Exception& e) {
    // The readers check types before converting; this is the net under them (found by
    // fuzzing: a complex key once got here).
    return exec::Status::Error(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (r.errors().empty()) return exec::Status::Ok();
  std::string message;
  for (const std::string& e : r.errors()) message += (message.empty() ? "" : "\n") + e;
  return exec::Status::Error(message);
}

exec::Status LoadConfig(const std::string& path, Config* config) {
  if (exec::Status s = exec::CheckInputFile(path, "config"); !s.ok()) return s;
  std::ifstream in(path);
  if (!in) return exec::Status::Error(path + ": cannot read config file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseConfig(text.str(), path, config);
}

namespace {
// Indexed by NavControllerKind.
constexpr const char* kControllerNames[] = {"reactive", "astar-dwa", "scripted"};
}  // namespace

const char* ToString(NavControllerKind kind) { return kControllerNames[static_cast<size_t>(kind)]; }

std::optional<NavControllerKind> ParseNavController(std::string_view text) {
  for (NavControllerKind k :
       {NavControllerKind::kReactive, NavControllerKind::kAstarDwa, NavControllerKind::kScripted}) {
    if (text == ToString(k)) return k;
  }
  return std::nullopt;
}

}  // namespace toponav::app
