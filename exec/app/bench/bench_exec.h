// `toponav bench exec`: the executive's own costs, each beside its peer in the same run.
#pragma once

#include <nlohmann/json.hpp>

namespace toponav::app::bench {

struct BenchExecArgs {
  int dispatch_frames = 20000;
  int dispatch_tasks = 16;
  int wakeups = 150;         // per sleep method, at the 20 ms frame
  double work_ms = 2.0;      // busy work per cycle in the wake-up test
  double replay_s = 120.0;   // simulated seconds recorded then replayed
  double long_run_s = 3600;  // simulated seconds of the peak-memory run
};

nlohmann::json BenchExec(const BenchExecArgs& args);

}  // namespace toponav::app::bench
