// The survey drive that gives localization its reference nodes until exploration does: poses
// every `spacing_m` along a scenario's tour (start, then each goal), each with the 360-degree
// laser scan (720 beams to 5.6 m, 5 mm noise) and the panorama rendered in the simulated world.
// The map is recorded in the log's meta record, so replay uses the very same nodes.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/localization/reference_map.h"
#include "exec/rng.h"
#include "exec/status.h"
#include "hal/sim/scenario.h"

namespace toponav::app {

// The survey's laser: 720 beams over 360 degrees to 5.6 m with 5 mm noise from `rng`, the
// returns in the robot frame (appended).
void SimulatedScan(const algorithms::OccupancyGrid& world, const algorithms::Pose2d& pose,
                   exec::Rng* rng, std::vector<double>* xs, std::vector<double>* ys);

algorithms::ReferenceMap SurveyReferenceMap(const algorithms::OccupancyGrid& world,
                                            const hal::sim::Scenario& scenario, double spacing_m,
                                            double robot_radius_m, uint64_t seed);

nlohmann::json ReferenceMapJson(const algorithms::ReferenceMap& map);
// Refuses (naming the entry) a malformed map.
exec::Status ReferenceMapFromJson(const nlohmann::json& j, algorithms::ReferenceMap* map);

}  // namespace toponav::app
