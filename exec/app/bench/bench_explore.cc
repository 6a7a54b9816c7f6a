#include "exec/app/bench/bench_explore.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "exec/app/session/session.h"

namespace toponav::app::bench {

std::vector<algorithms::Pose2d> SpreadStarts(const algorithms::OccupancyGrid& world,
                                             const algorithms::Pose2d& centre, double clearance_m,
                                             int count) {
  const double cell = std::max(0.1, world.resolution_m());
  const double x0 = world.origin_x_m(), y0 = world.origin_y_m();
  const int w = static_cast<int>(world.width() * world.resolution_m() / cell);
  const int h = static_cast<int>(world.height() * world.resolution_m() / cell);
  const auto cx = [&](int i) { return x0 + (i + 0.5) * cell; };
  const auto cy = [&](int j) { return y0 + (j + 0.5) * cell; };
  std::vector<uint8_t> seen(static_cast<size_t>(w) * h, 0);
  std::vector<std::pair<int, int>> reach;
  const int si = static_cast<int>((centre.x_m - x0) / cell),
            sj = static_cast<int>((centre.y_m - y0) / cell);
  if (si < 0 || sj < 0 || si >= w || sj >= h) return {};
  reach.push_back({si, sj});
  seen[static_cast<size_t>(sj) * w + si] = 1;
  for (size_t head = 0; head < reach.size(); ++head) {
    const auto [i, j] = reach[head];
    constexpr int kDi[4] = {1, -1, 0, 0}, kDj[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int ni = i + kDi[k], nj = j + kDj[k];
      if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
      uint8_t& s = seen[static_cast<size_t>(nj) * w + ni];
      if (s || world.DiskOverlaps(cx(ni), cy(nj), clearance_m)) continue;
      s = 1;
      reach.push_back({ni, nj});
    }
  }
  // The reachable area's bounding box, its quadrants' centres (or its own centre).
  double min_x = 1e18, max_x = -1e18, min_y = 1e18, max_y = -1e18;
  for (const auto& [i, j] : reach) {
    min_x = std::min(min_x, cx(i));
    max_x = std::max(max_x, cx(i));
    min_y = std::min(min_y, cy(j));
    max_y = std::max(max_y, cy(j));
  }
  std::vector<std::pair<double, double>> targets;
  if (count <= 1) {
    targets.push_back({0.5 * (min_x + max_x), 0.5 * (min_y + max_y)});
  } else {
    for (double fy : {0.25, 0.75})
      for (double fx : {0.25, 0.75})
        targets.push_back({min_x + fx * (max_x - min_x), min_y + fy * (max_y - min_y)});
  }
  std::vector<algorithms::Pose2d> out;
  for (size_t t = 0; t < targets.size() && static_cast<int>(out.size()) < count; ++t) {
    double best = 1e18;
    algorithms::Pose2d p;
    for (const auto& [i, j] : reach) {
      const double d = std::hypot(cx(i) - targets[t].first, cy(j) - targets[t].second);
      if (d < best) {
        best = d;
        p = {cx(i), cy(j), 0.0};
      }
    }
    out.push_back(p);
  }
  return out;
}

namespace {

int BenchOneStart(const BenchExploreArgs& args, nlohmann::json* out) {
  std::vector<std::string> methods;
  if (args.method == "both" || args.method == "vantage") methods.push_back("vantage");
  if (args.method == "both" || args.method == "frontier") methods.push_back("frontier");
  nlohmann::json runs = nlohmann::json::array();
  nlohmann::json world = nullptr, free_area = nullptr, start = nullptr;
  for (const std::string& method : methods) {
    SimArgs sim;
    sim.config = args.config;
    sim.config.explore.task.method = *ParseExploreMethod(method);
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

}  // namespace

int BenchExplore(const BenchExploreArgs& args, nlohmann::json* out) {
  if (args.starts <= 0 || args.has_start) return BenchOneStart(args, out);
  SimArgs probe;
  probe.config = args.config;
  probe.world_path = args.world;
  probe.scenario_path = args.scenario;
  hal::sim::Scenario scenario;
  hal::sim::World world;
  if (exec::Status s = PrepareSimWorld(probe, &scenario, &world); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  const std::vector<algorithms::Pose2d> starts =
      SpreadStarts(world.grid, scenario.start, args.config.robot.radius_m + 0.1, args.starts);
  nlohmann::json all = nlohmann::json::array();
  for (size_t i = 0; i < starts.size(); ++i) {
    BenchExploreArgs one = args;
    one.has_start = true;
    one.start = starts[i];
    one.out_dir = args.out_dir + "/start" + std::to_string(i + 1);
    nlohmann::json r;
    if (const int code = BenchOneStart(one, &r); code != 0) return code;
    if (!args.quiet) spdlog::info("bench explore: start {}/{} done", i + 1, starts.size());
    all.push_back(r);
  }
  *out = {{"world", args.world.empty() ? args.scenario : args.world}, {"starts", all}};
  return 0;
}

}  // namespace toponav::app::bench
