#include "exec/app/bench/sim_probe.h"

#include <spdlog/spdlog.h>

namespace toponav::app::bench {

bool ProbeSimWorld(const SimArgs& probe, const char* no_goals, hal::sim::Scenario* scenario,
                   hal::sim::World* world) {
  if (exec::Status s = PrepareSimWorld(probe, scenario, world); !s.ok()) {
    spdlog::error("{}", s.message());
    return false;
  }
  if (scenario->goals.empty()) {
    spdlog::error("{}: {}", scenario->source, no_goals);
    return false;
  }
  return true;
}

}  // namespace toponav::app::bench
