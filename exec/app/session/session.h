// The three ways toponav runs the same stack: on the robot, in simulation, and in replay of a
// recorded log. Each returns the process exit code: 0 the mission was done, 1 it ran but failed,
// 2 bad input, 128 + N when signal N stopped it (outcome.h has the outcomes).
#pragma once

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/geometry/pose2d.h"
#include "exec/app/config/config.h"
#include "hal/sim/scenario.h"
#include "hal/sim/world_loader.h"

namespace toponav::app {

inline constexpr uint64_t kRoomPaintSeed = 1;

// A mission, for `sim` and `run` alike. "explore": explore from nothing (and save the map file,
// docs/map_format.md, to save_map_path). Or a saved map (map_path) to localize on from map_start
// (default: where the mapping mission started) and route over: the goals of goals_path (a goal
// list) or route_to, in the map's frame. Neither: `run` holds the robot still, `sim` drives the
// scenario's goals.
struct MissionArgs {
  // Goals may come from outside (the ROS bridge): a map run needs no --goals or --route-to.
  bool operator_goals = false;
  std::string mission;
  std::string save_map_path;
  std::string map_path;
  std::string goals_path;
  bool has_route_to = false;
  algorithms::Pose2d route_to;
  bool has_map_start = false;
  algorithms::Pose2d map_start;
};

// --ros: bridge the run to a ROS 1 master (exec/app/ros/ros_bridge.h: topics out, goals and
// initial poses in, recorded in the log). speed: pace the run's frames at `speed` times the wall
// clock (sim and replay; < 0: --ros alone paces at 1, without --ros as fast as it goes).
struct RosArgs {
  bool ros = false;
  double speed = -1.0;
  double PacedSpeed() const { return speed > 0 ? speed : ros ? 1.0 : 0.0; }
};

struct SimArgs : MissionArgs, RosArgs {
  Config config;
  std::string world_path;     // overrides the scenario's world
  std::string scenario_path;  // empty: an empty 12 m x 12 m room, start at its centre
  std::string out_dir = "out";
  double duration_s = -1.0;  // < 0: config sim.duration_s
  bool record = false;
  bool quiet = false;      // no table on stdout (benchmarks)
  bool has_start = false;  // --start: overrides the scenario's (or the free spot's) start
  algorithms::Pose2d start;
  // In sim the map is saved whenever nodes were added in the last 2 % of the run, and at its
  // end.
  // Room labels (labels.json, as the floor plans have them): the simulated camera paints each
  // room its own way (paint seed kRoomPaintSeed: the world's look, the same in every run).
  std::string labels_path;
  const std::atomic<bool>* stop = nullptr;        // set by SIGINT / SIGTERM / SIGHUP: ends the run
  const std::atomic<int>* stop_signal = nullptr;  // which of them (the outcome names it)
  bool overwrite = false;  // --overwrite: the CLI clears an earlier run's outputs in out_dir
  std::string command;     // the command line, for the output folder's lock
  bool verbose = false;    // --verbose: the task and CPU tables on stdout (always in summary.json)
  bool record_if_space = false;  // as RunArgs
};

// On the robot the map is saved when the run ends (Ctrl-C included), once the base is stopped.
struct RunArgs : MissionArgs, RosArgs {
  Config config;
  std::string out_dir = "out";
  double duration_s = -1.0;  // < 0: until *stop
  bool record = false;
  // --record-if-space: too little free space for the log starts the run without recording
  // (instead of refusing it).
  bool record_if_space = false;
  const std::atomic<bool>* stop = nullptr;  // set by SIGINT / SIGTERM / SIGHUP: safe stop
  const std::atomic<int>* stop_signal = nullptr;
  bool overwrite = false;
  std::string command;
  bool verbose = false;
};

struct ReplayArgs : RosArgs {
  std::string log_path;
  bool verify = false;
  bool quiet = false;
};

// Results other tools and benchmarks use.
struct SessionResult {
  int exit_code = 0;
  int64_t frames = 0;
  std::string run_hash;
  double wall_s = 0.0;
  long peak_rss_kb = 0;
  int collisions = 0;
  size_t goals_reached = 0;
  size_t goals_total = 0;
  // Navigation (simulation with goals): per goal, in order.
  struct Goal {
    std::string outcome;  // arrived | no progress | blocked | pending
    double end_s = 0.0;
    double heading_error_rad = 0.0;       // |truth yaw - goal yaw| when it ended
    double position_error_m = 0.0;        // truth distance to the goal when it ended
    double heading_error_odom_rad = 0.0;  // the same by the robot's own odometry
  };
  std::vector<Goal> goals;
  std::string controller;         // reactive | astar-dwa | scripted
  double nav_time_s = 0.0;        // when the last goal ended (or the run's end)
  double path_length_m = 0.0;     // ground truth, sampled each frame
  double loc_error_m_mean = 0.0;  // map-frame estimate against truth (localization.enabled)
  double loc_error_rad_mean = 0.0;
  double drive_cpu_us_p50 = 0.0;
  double drive_cpu_us_p99 = 0.0;
  // An explore mission's figures (summary.json's `exploration`); null otherwise.
  nlohmann::json exploration;
};

SessionResult RunSim(const SimArgs& args);
// The world and scenario a sim run would use (the scenario's, --world's, BARN's start and goal,
// or an empty room), checked against each other.
exec::Status PrepareSimWorld(const SimArgs& args, hal::sim::Scenario* scenario,
                             hal::sim::World* world);
SessionResult RunRobot(const RunArgs& args);
SessionResult RunReplay(const ReplayArgs& args);

std::string HashHex(uint64_t hash);
long PeakRssKb();

}  // namespace toponav::app
