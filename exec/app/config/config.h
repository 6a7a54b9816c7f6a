// The one typed configuration of toponav (config/kobuki.yaml), loaded with defaults and
// validated: unknown keys, wrong types and out-of-range values are errors that name the file,
// line and key (exit 2 at the command line).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exec/status.h"
#include "exec/task_table.h"

namespace toponav::app {

struct ExecutiveConfig {
  int frame_ms = 20;
  double budget_margin = 0.2;
  uint64_t seed = 1;
  bool sched_fifo = true;
  int priority = 80;
  bool mlockall = true;
};

struct RecordConfig {
  int chunk_kb = 64;
  // The disk a recording needs (session_internal.h, RecordingPlan): the log's rate, measured on
  // the demo's runs with the camera (docs/outputs.md), the duration assumed for a run until
  // Ctrl-C, and the room kept free for the map and the summary (recording stops there).
  double log_kb_per_s = 400.0;
  double open_ended_s = 600.0;
  int keep_free_mb = 64;
};

struct RobotConfig {
  double wheel_base_m = 0.230;
  double wheel_radius_m = 0.035;
  double ticks_per_rev = 2578.33;
  double max_speed_mps = 0.7;
  double max_yaw_rate_radps = 3.14159;
  double max_accel_mps2 = 0.5;
  double max_yaw_accel_radps2 = 3.5;
  bool use_gyro_heading = true;
  double gyro_bias_tau_s = 60.0;  // the gyro bias learned at rest (wheel_odometry.h); 0: off
  double radius_m = 0.177;
  double laser_front_x_m = 0.10;  // mounting poses in base_link
  double laser_front_y_m = 0.0;
  double laser_front_yaw_rad = 0.0;
  double laser_rear_x_m = -0.10;
  double laser_rear_y_m = 0.0;
  double laser_rear_yaw_rad = 3.14159265358979;
};

struct SafetyConfig {
  double cmd_timeout_s = 0.6;
  double base_timeout_s = 0.1;
  double laser_timeout_s = 0.3;
  double stop_distance_m = 0.08;  // margin kept ahead of the robot, plus the braking distance
};

// The scripted drive (nav.controller: scripted, set explicitly): a rounded square without goals.
struct DriveConfig {
  double speed_mps = 0.3;
  double yaw_rate_radps = 0.8;
  double straight_s = 4.0;
};

// Navigation to the goal sequence (thesis chapter 2; the README lists every key). The defaults are
// table 2.2's where it gives one, with the Kobuki's speed and tighter arrival thresholds.
enum class NavControllerKind { kReactive, kAstarDwa, kScripted };
// "reactive", "astar-dwa", "scripted": the config's and the summary's words.
const char* ToString(NavControllerKind kind);
std::optional<NavControllerKind> ParseNavController(std::string_view text);

struct NavConfig {
  NavControllerKind controller = NavControllerKind::kReactive;
  double v_max_mps = 0.4;
  double omega_max_radps = 1.0;
  double tau_c_m = 0.10;        // arrival: position
  double tau_alpha_rad = 0.03;  // arrival: heading
  double slow_radius_m = 0.5;
  double tau_d = 0.05;     // segment split at this relative range jump (eq. 2.10)
  double rho_max_m = 0.2;  // largest covering disk
  double k = 4.0;          // goal weight against obstacles (eq. 2.3)
  double eta1 = 1.0;       // eq. 2.4
  double eta2 = 1.0;
  double margin_m = 0.05;         // kept beyond robot radius + disk radius by the potential
  double influence_m = 0.15;      // obstacle influence scale of the potential
  double delta_p_m = 0.03;        // accessibility margin (eq. 2.8)
  int imagine_steps = 50;         // k_max
  double memory_horizon_s = 9.0;  // K dt
  double progress_timeout_s = 20.0;
  double blocked_timeout_s = 10.0;
  // A* + DWA baseline (table 2.2, appendix A)
  double path_bias = 72.0;
  double goal_bias = 24.0;
  int vx_samples = 10;
  int vth_samples = 20;
  double sim_time_s = 3.0;
  double tau_b = 0.5;
  double costmap_size_m = 24.0;
  // DWA samples no forward speed where the safety governor would hold it, and turns in place
  // (algorithms/navigation/astar_dwa_navigator.h); off: the baseline as the thesis ran it.
  bool dwa_respects_governor = false;
  // A* + DWA's A* on a worker (tasks/nav/nav_task.h): the drive row then declares DWA's budget,
  // not the whole flood's; off: A* inside the drive step, as the thesis ran it.
  bool astar_on_worker = false;
  // The guide (beyond the thesis): a route over what the lasers have mapped, for both
  // controllers (algorithms/navigation/route_grid.h).
  bool guide = true;
  double guide_size_m = 100.0;  // its grid's side, centred on the start
  double guide_cell_m = 0.1;
  double guide_replan_s = 1.0;
  int guide_expansions = 2500;  // per 200 ms step: about 1 ms
};

// Localization against reference nodes (thesis chapter 4): the nodes of a map saved by an
// exploration (--map M). With no map it stays off, with a warning.
struct LocalizationConfig {
  bool enabled = false;
  int laser_every = 2;           // every 2nd merged scan: 5 Hz
  int camera_every_frames = 25;  // at most 2 Hz
  // The EKF's process noise and gate (algorithms/localization/pose_ekf.h); these defaults are
  // the Kobuki's, tuned on nothing but its datasheet's odometry error.
  double ekf_q_xy_per_m = 0.01;      // position variance per metre driven (m^2/m)
  double ekf_q_xy_per_s = 1e-6;      // and per second (m^2/s)
  double ekf_q_yaw_per_rad = 0.001;  // heading variance per radian turned (rad^2/rad)
  double ekf_q_yaw_per_s = 1e-6;     // and per second (rad^2/s)
  double ekf_gate_chi2 = 16.27;      // 3 dof, 99.9 %
  int ekf_reacquire_after = 0;       // gated absolute fixes in a row before re-acquiring (0: never)
  // laser_loc keeps the EKF's prior along a direction the scan constrains with less than this
  // (scan_matcher.h degenerate_info; a corridor's axis), once anchored (laser_loc_task.h); 0: off.
  double match_degenerate_info = 2.0;
  // laser_loc refines with the scan's points at least this far apart (scan_matcher.h
  // refine_spacing_m; 0: every point).
  double match_spacing_m = 0.03;
  // A map run that has fused no fix this long after the EKF started is ended (not_localized)
  // instead of driving blind on odometry (mission_outcome.h); 0: never.
  double give_up_s = 20.0;
  // With no map: laser_loc's reference nodes are the robot's own scans, one every
  // keyframe_spacing_m, at most keyframes_max (tasks/localization/laser_loc_task.h), and the
  // stack drives on the EKF's pose in the odom frame at the start. Off: no map, no localization.
  bool keyframes = false;
  double keyframe_spacing_m = 0.8;
  int keyframes_max = 1000;
};

// Exploration (thesis chapter 3; the README lists every key): the thesis's parameters of
// section 3.7 scaled from its 30 m outdoor laser to the URG-04LX indoors, and explore_lite's
// explore.launch values for the frontier peer.
struct ExploreConfig {
  std::string method = "vantage";  // vantage | frontier
  double tau_max_m = 5.6;          // the laser's range
  int bins = 360;                  // bubble pan bins
  double tau_d_deg = 45.0;         // widest open segment (eq. 3.4)
  double tau_s_m = 2.0;            // step (the thesis's)
  double tau_p_m = 1.8;            // overlap threshold (< tau_s; thesis 1.9 m)
  double eps_minus_deg = 0.0;
  double eps_plus_deg = 90.0;
  double tau_l_deg = 5.0;
  double tau_u_deg = 45.0;
  double min_utility_m = 1.0;  // beyond the thesis: xi below this is no movement direction
  // Beyond the thesis: the first step the first base point's last pass asks for
  // (local_decisions.h).
  double short_step_m = 0.6;
  double min_move_m = 0.5;
  double settle_s = 0.5;
  double timeout_s = 180.0;  // no new vantage point (or frontier goal) for this long: the end
  double fault_timeout_s = 10.0;
  int max_nodes = 400;
  bool pose_graph = true;    // optimize the node graph when a loop closes (explored_map.h)
  int loop_candidates = 3;   // nearest other nodes matched at each new node
  double loop_near_m = 3.0;  // within this distance of the new node's estimate
  double match_degenerate_info = 2.0;  // scan_matcher.h degenerate_info for node matches (0: off)
  double sim_duration_s = 1800.0;      // sim --mission explore: the run's limit
  // The frontier peer (explore_lite's explore.launch)
  double potential_scale = 3.0;
  double gain_scale = 1.0;
  double min_frontier_size_m = 0.75;
  double progress_timeout_s = 30.0;
  double planner_frequency_hz = 0.33;
  bool source_scaling = true;  // the source's second multiplication by the cell size
  double grid_size_m = 60.0;   // the peer's occupancy grid, centred on the start
  double grid_cell_m = 0.1;
};

// Places (thesis appendix D, the TSC model; the README lists every key): detection thresholds,
// the recognition threshold tau_r and the feature weights (algorithms/places/). Appendix D gives
// no values; these were tuned on the tuning split of docs/benchmarks.md ("Places").
// ros.*: the ROS bridge (`--ros`, README "ROS").
struct RosConfig {
  // Take /cmd_vel (geometry_msgs/Twist) from ROS while the robot has no mission (teleoperation),
  // through the safety task's limits and hazard stops; a command older than cmd_vel_timeout_s
  // stops the robot (a dead-man). Off by default: the robot never moves on a stray /cmd_vel.
  bool accept_cmd_vel = false;
  double cmd_vel_timeout_s = 0.5;
};

struct PlacesConfig {
  double min_mean = 20.0;  // informative: panorama grey mean in [min_mean, max_mean]
  double max_mean = 235.0;
  double min_variance = 25.0;  // and grey variance at least this
  double tau_c = 0.1;          // coherency: feature distance to the previous frame
  double tau_m = 0.04;         // and to the place's mean (0: not tested; beyond the thesis)
  int tau_w = 5;               // window: incoherent frames that end a place
  int tau_n = 1;               // gap: coherent frames that close the window
  int tau_p = 2;               // plenitude: frames a place needs
  // Beyond the thesis: a place also ends where the visual connectivity of the laser views to the
  // last tau_v_frames frames, less w_step times the feature step, drops below tau_v (0: off),
  // confirmed by the next frame (place_learner.h).
  double tau_v = 0.6;
  int tau_v_frames = 4;
  double tau_v_confirm = 0.1;
  double w_step = 2.0;
  double tau_gate = 0.0;  // and a full window ends a place only below this connectivity (0: off)
  double tau_r = 0.08;    // recognition cost threshold (eq. D.2)
  int harmonics = 1;      // camera features: DFC magnitudes I(m, n), m, n < harmonics
  double w_camera = 1.0;  // feature weights (place_features.h)
  double w_laser = 0.0;   // the laser's depth profile did not help on the tuning split
  int max_places = 512;
  int memory_harmonics = 2;     // the place memory's features (recognition): I(0, n), n below
  double memory_w_laser = 0.0;  // and the laser's weight there
  // The appearance stream an explore mission records for place detection: a frame every this
  // much travel (the tuning's COLD node sequences are 0.4 m apart), at most max_frames.
  double frame_spacing_m = 0.4;
  int max_frames = 4000;
  // Learn the places as the robot explores and grow the hierarchy over them (issue 14): the
  // saved map keeps those places. Off: the places are found in the stream after the mission.
  bool online = true;
};

struct SimConfig {
  double duration_s = 60.0;
  double laser_noise_stddev_m = 0.005;
  double wheel_slip_stddev = 0.01;     // relative speed noise per wheel
  double gyro_noise_stddev_dps = 0.1;  // white noise on the rate
  double gyro_bias_dps = 0.05;
};

struct DeviceConfig {
  std::string base_port = "/dev/kobuki";
  bool lasers_enabled = true;  // false: a base-only robot (the safety task then needs no scan)
  std::string laser_front_port = "/dev/laser_front";
  std::string laser_rear_port = "/dev/laser_rear";
  bool camera_enabled = false;
  int camera_index = 0;
  double camera_center_x_px = -1.0;  // mirror centre and radii in the raw image; < 0: automatic
  double camera_center_y_px = -1.0;
  double camera_radius_min_px = -1.0;
  double camera_radius_max_px = -1.0;
};

struct Config {
  std::string source = "(defaults)";
  std::string text;  // the YAML as read, recorded in the log's meta record
  ExecutiveConfig executive;
  RecordConfig record;
  RobotConfig robot;
  SafetyConfig safety;
  DriveConfig drive;
  NavConfig nav;
  LocalizationConfig localization;
  ExploreConfig explore;
  PlacesConfig places;
  RosConfig ros;
  SimConfig sim;
  DeviceConfig devices;
  // Per-task overrides of the built-in table, by task name.
  // period/offset/budget of -1 keep the built-in value.
  std::map<std::string, exec::TaskSpec> task_overrides;
  // The criticality and overload texts as given ("" = keep the built-in value).
  std::map<std::string, std::pair<std::string, std::string>> task_override_text;
  // Where each override is: "file:line: key 'tasks.NAME'", for messages about it.
  std::map<std::string, std::string> task_override_where;
};

// Loads `path`; on failure *error lists every problem found, one per line.
exec::Status LoadConfig(const std::string& path, Config* config);
// Parses YAML text (`name` is used in messages).
exec::Status ParseConfig(const std::string& text, const std::string& name, Config* config);

}  // namespace toponav::app
