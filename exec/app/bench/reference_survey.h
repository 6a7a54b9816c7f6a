// The thesis protocol's reference nodes (chapter 4): poses every `spacing_m` along a scenario's
// tour (start, then each goal), each with the 360-degree laser scan (720 beams to 5.6 m, 5 mm
// noise) and the panorama rendered in the simulated world at the true pose. Ground truth by
// construction, as the thesis's references were: for `bench loc` and tests only. No mission
// uses it (the robot localizes on the map it explored, `--map`); the robot's path does not link
// it (toponav_survey).
#pragma once

#include <cstdint>
#include <vector>

#include "algorithms/geometry/occupancy_grid.h"
#include "algorithms/localization/reference_map.h"
#include "exec/rng.h"
#include "hal/sim/scenario.h"

namespace toponav::app {

// The survey's laser: 720 beams over 360 degrees to 5.6 m with 5 mm noise from `rng`, the
// returns in the robot frame (appended).
void SimulatedScan(const algorithms::OccupancyGrid& world, const algorithms::Pose2d& pose,
                   exec::Rng* rng, std::vector<double>* xs, std::vector<double>* ys);

algorithms::ReferenceMap SurveyReferenceMap(const algorithms::OccupancyGrid& world,
                                            const hal::sim::Scenario& scenario, double spacing_m,
                                            double robot_radius_m, uint64_t seed);

}  // namespace toponav::app
