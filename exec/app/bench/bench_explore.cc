#include "exec/app/bench/bench_explore.h"

#include <spdlog/spdlog.h>

#include <vector>

#include "exec/app/session/session.h"

namespace toponav::app::bench {

int BenchExplore(const BenchExploreArgs& args, nlohmann::json* out) {
  std::vector<std::string> methods;
  if (args.method == "both" || args.method == "vantage") methods.push_back("vantage");
  if (args.method == "both" || args.method == "frontier") methods.push_back("frontier");
  nlohmann::json runs = nlohmann::json::array();
  nlohmann::json world = nullptr, free_area = nullptr, start = nullptr;
  for (const std::string& method : methods) {
    SimArgs sim;
    sim.config = args.config;
    sim.config.explore.method = method;
    sim.world_path = args.world;
    sim.scenario_path = args.scenario;
    sim.has_start = args.has_start;
    sim.start = args.start;
    sim.mission = "explore";
    sim.out_dir = args.out_dir + "/" + method;
    sim.quiet = true;
    const SessionResult r = RunSim(sim);
    if (r.exit_code == 2) return 2;
    if (r.exploration.is_null()) {
      spdlog::error("bench explore: the {} run did not explore", method);
      return 1;
    }
    const nlohmann::json& e = r.exploration;
    if (world.is_null()) {
      world = args.world.empty() ? args.scenario : args.world;
      free_area = e["free_area_m2"];
      start = e["start"];
    }
    runs.push_back(
        {{"method", method},
         {"coverage", e["coverage"]},
         {"overlap", e["overlap"]},
         {"nodes", e["nodes"]},
         {"path_length_m", e["path_length_m"]},
         {"path_to_95_m", e["path_to_95_m"]},
         {"time_s", static_cast<double>(r.frames) * sim.config.executive.frame_ms * 1e-3},
         {"t90_s", e["t90_s"]},
         {"t99_s", e["t99_s"]},
         {"collisions", r.collisions},
         {"finished", e["finished"]},
         {"end", e["end"]},
         {"node_error_m_mean", e["node_error_m_mean"]},
         {"node_error_m_max", e["node_error_m_max"]},
         {"explore_us_p50", e["explore_us_p50"]},
         {"explore_us_p99", e["explore_us_p99"]},
         {"explore_budget_us", e["explore_budget_us"]},
         {"out", sim.out_dir}});
  }
  *out = {{"world", world}, {"start", start}, {"free_area_m2", free_area}, {"runs", runs}};
  return 0;
}

}  // namespace toponav::app::bench
