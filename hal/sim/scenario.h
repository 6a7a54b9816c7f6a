// What a simulation run is made of (issue "HAL ..." item 6): the world, the start pose, the goal
// sequence, obstacles that appear during the run, device faults, a time limit and a seed.
// Parsed from a scenario YAML by hal/sim/scenario_loader.cc.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algorithms/geometry/pose2d.h"

namespace toponav::hal::sim {

struct SimObstacle {
  double appear_s = 0.0;
  bool circle = true;
  double x_m = 0.0, y_m = 0.0, r_m = 0.0;   // circle
  std::vector<algorithms::Pose2d> polygon;  // polygon vertices (yaw unused)
};

struct SimFault {
  enum class Kind { kDropout, kUnplug, kCorrupt };
  enum class Device { kBase, kLaserFront, kLaserRear };
  Kind kind = Kind::kDropout;
  Device device = Device::kBase;
  double at_s = 0.0;
  double duration_s = 0.0;  // dropout and unplug
  int bytes = 0;            // corrupt: garbage bytes injected into the device's stream
};

// A whole mission in the scenario file (`mission:`), what `sim --mission/--map/...` give:
//   mission: {kind: explore, save_map: map.tpm}
//   mission: {kind: map, map: map.tpm, goals: tour.yaml | route_to: {x, y, yaw},
//             map_start: {x, y, yaw}}
// `map` and `goals` are resolved against the scenario's folder; `save_map` against the run's
// output folder (an output). Options on the command line replace the whole block.
struct ScenarioMission {
  bool present = false;
  std::string kind;  // "explore" or "map"
  std::string save_map, map, goals;
  bool has_route_to = false;
  algorithms::Pose2d route_to;
  bool has_map_start = false;
  algorithms::Pose2d map_start;
};

struct Scenario {
  std::string source;
  std::string world_path;  // resolved against the scenario's folder
  double resolution_m = 0.05;
  algorithms::Pose2d start;
  std::vector<algorithms::Pose2d> goals;
  // A routed mission's last goal in the world (set from `mission:` or --route-to with --map;
  // a top-level route_to key is refused: routing needs a saved map).
  bool has_route_to = false;
  algorithms::Pose2d route_to;
  std::vector<SimObstacle> obstacles;
  std::vector<SimFault> faults;
  ScenarioMission mission;
  double time_limit_s = 120.0;
  uint64_t seed = 1;
  bool has_seed = false;
};

}  // namespace toponav::hal::sim
