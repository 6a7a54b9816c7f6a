// Reads a simulation scenario YAML (hal/sim/scenario.h):
//   world: two_rooms.yaml        # relative to the scenario file; .yaml (map_server), .map, .world
//   resolution_m: 0.05           # for Moving AI .map worlds
//   start: {x: 1.0, y: 1.0, yaw: 0.0}
//   goals: [{x: 2.0, y: 1.0, yaw: 0.0}, ...]
//   obstacles: [{appear_s: 5, circle: {x: 3, y: 1, r: 0.2}}, {appear_s: 8, polygon: [[x, y], ...]}]
//   faults: [{at_s: 10, device: laser_front, kind: dropout, duration_s: 1.0},
//            {at_s: 12, device: base, kind: corrupt, bytes: 64}]   # kinds: dropout, unplug,
//            corrupt
//   time_limit_s: 120
//   seed: 3
// Every error names the file, the line and the key; unknown keys are errors.
#pragma once

#include <string>
#include <vector>

#include "exec/status.h"
#include "hal/sim/scenario.h"
#include "hal/sim/world_loader.h"

namespace toponav::hal::sim {

exec::Status LoadScenario(const std::string& path, Scenario* scenario);
// A goal list (`goals: [{x, y, yaw}, ...]`, at least one; for `--goals` on a saved map, in the
// map's frame). Errors name the file, line and key.
exec::Status LoadGoalList(const std::string& path, std::vector<algorithms::Pose2d>* goals);
// Rejects a start or goal outside the world or within robot_radius_m of a wall.
exec::Status CheckScenarioAgainstWorld(const Scenario& scenario, const World& world,
                                       double robot_radius_m);

}  // namespace toponav::hal::sim
