// `toponav bench hal`: decoder throughput for both device protocols (against the line rate the
// device needs) and the speed of the whole simulated stack (against real time and the 200x goal).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace toponav::app::bench {

struct BenchHalArgs {
  std::string scenario;  // for the simulation speed; empty: the built-in empty room
  double sim_s = 120.0;
  int repeats = 5;
};

nlohmann::json BenchHal(const BenchHalArgs& args);

}  // namespace toponav::app::bench
