// The world and scenario a benchmark drives, prepared and checked as `sim` would (the same
// refusals), with at least one goal. Prints the error and returns false otherwise.
#pragma once

#include "exec/app/session/session.h"
#include "hal/sim/scenario.h"
#include "hal/sim/world_loader.h"

namespace toponav::app::bench {

// `no_goals` is the message when the scenario has none ("the tour needs goals").
bool ProbeSimWorld(const SimArgs& probe, const char* no_goals, hal::sim::Scenario* scenario,
                   hal::sim::World* world);

}  // namespace toponav::app::bench
