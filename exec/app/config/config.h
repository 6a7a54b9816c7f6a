// The one typed configuration of toponav (config/kobuki.yaml), loaded with defaults and
// validated: unknown keys, wrong types and out-of-range values are errors that name the file,
// line and key (exit 2 at the command line). Config holds the tasks' and algorithms' own
// parameter structs, so that each quantity has one default (the struct's); the keys, ranges and
// docs are the tables beside those structs, mounted in config_fields.cc
// (docs/configuration.md is generated from them: `toponav check-config --list-keys`).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "algorithms/localization/pose_ekf.h"
#include "algorithms/odometry/wheel_odometry.h"
#include "algorithms/places/place_learner.h"
#include "algorithms/safety/velocity_governor.h"
#include "exec/status.h"
#include "exec/task_table.h"
#include "tasks/drive/scripted_drive_task.h"
#include "tasks/explore/explore_task.h"
#include "tasks/nav/guide_task.h"
#include "tasks/nav/nav_task.h"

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

// The robot's geometry that no algorithm owns (its limits are the safety governor's, its
// odometry the odometry's: Config::governor, Config::odometry).
struct RobotConfig {
  double wheel_radius_m = 0.035;
  double ticks_per_rev = 2578.33;
  double radius_m = 0.177;
  double laser_front_x_m = 0.10;  // mounting poses in base_link
  double laser_front_y_m = 0.0;
  double laser_front_yaw_rad = 0.0;
  double laser_rear_x_m = -0.10;
  double laser_rear_y_m = 0.0;
  double laser_rear_yaw_rad = 3.14159265358979;
};

// Navigation to the goal sequence (thesis chapter 2): the nav task's and the guide's own
// parameter structs (their tables beside them list nav.*), and the choices the stack makes.
enum class NavControllerKind : uint8_t { kReactive, kAstarDwa, kScripted };
// "reactive", "astar-dwa", "scripted": the config's and the summary's words.
const char* ToString(NavControllerKind kind);
std::optional<NavControllerKind> ParseNavController(std::string_view text);

struct NavConfig {
  NavControllerKind controller = NavControllerKind::kReactive;
  // The guide (beyond the thesis): a route over what the lasers have mapped, for both
  // controllers (algorithms/navigation/route_grid.h); off: no guide row.
  bool guide = true;
  tasks::NavTaskParams task;  // the speeds there are capped by the governor's (NavParamsFrom)
  tasks::GuideTaskParams guide_task;
};

// Localization against reference nodes (thesis chapter 4): the nodes of a map saved by an
// exploration (--map M), or with no map the robot's own scans (keyframes, below).
struct LocalizationConfig {
  bool enabled = true;
  int laser_every = 2;           // every 2nd merged scan: 5 Hz
  int camera_every_frames = 25;  // at most 2 Hz
  algorithms::PoseEkfParams ekf;
  // laser_loc keeps the EKF's prior along a direction the scan constrains with less than this
  // (scan_matcher.h degenerate_info; a corridor's axis), once anchored (laser_loc_task.h); 0: off.
  double match_degenerate_info = 2.0;
  // laser_loc refines with the scan's points at least this far apart (scan_matcher.h
  // refine_spacing_m; 0: every point).
  double match_spacing_m = 0.03;
  // A map run that has fused no fix this long after the EKF started is ended (not_localized)
  // instead of driving blind on odometry (mission_outcome.h); 0: never.
  double give_up_s = 20.0;
  // With no map and goals to drive to: laser_loc's reference nodes are the robot's own scans,
  // one every keyframe_spacing_m, at most keyframes_max (tasks/localization/laser_loc_task.h),
  // and the stack drives on the EKF's pose in the odom frame at the start. Off: no map, no
  // localization (the goals then drift with the odometry against the walls).
  bool keyframes = true;
  double keyframe_spacing_m = 0.8;
  int keyframes_max = 1000;
};

// Exploration (thesis chapter 3): the explore task's own parameter structs (the vantage points,
// the frontier peer with explore_lite's explore.launch values, the node graph; their tables
// list explore.*), and what several of them share.
const char* ToString(tasks::ExploreMethod method);  // "vantage", "frontier"
std::optional<tasks::ExploreMethod> ParseExploreMethod(std::string_view text);

struct ExploreConfig {
  double tau_max_m = 5.6;  // the laser's range: the bubble's, the places' and the maps' too
  double planner_frequency_hz = 0.33;  // the frontier peer's planner (explore_lite's)
  double sim_duration_s = 1800.0;      // sim --mission explore: the run's limit
  tasks::ExploreTaskParams task;
};

// Places (thesis appendix D, the TSC model): the place learner's own parameter structs (the
// detector, the memory, the visibility boundary, the features; their tables list places.*).
// Appendix D gives no values; these were tuned on the tuning split of docs/benchmarks/places.md.
struct PlacesConfig {
  algorithms::PlaceLearnerParams learner;
};

// ros.*: the ROS bridge (`--ros`, docs/robot.md "ROS").
struct RosConfig {
  // Take /cmd_vel (geometry_msgs/Twist) from ROS while the robot has no mission (teleoperation),
  // through the safety task's limits and hazard stops; a command older than cmd_vel_timeout_s
  // stops the robot (a dead-man). Off by default: the robot never moves on a stray /cmd_vel.
  bool accept_cmd_vel = false;
  double cmd_vel_timeout_s = 0.5;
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
  algorithms::WheelOdometryParams odometry;  // robot.wheel_base_m, robot.use_gyro_heading, ...
  algorithms::GovernorLimits governor;       // robot.max_*, safety.*
  tasks::ScriptedDriveParams drive;          // drive.* (nav.controller: scripted)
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
