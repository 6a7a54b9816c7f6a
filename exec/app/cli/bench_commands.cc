// `toponav bench ...`: the benchmarks (exec, hal, nav, loc, ekf, scan-match, hier), each printing
// one JSON document (on one line with --json). Their code is in bench/; this file is their
// options.
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include "exec/app/bench/bench_ekf.h"
#include "exec/app/bench/bench_exec.h"
#include "exec/app/bench/bench_hal.h"
#include "exec/app/bench/bench_hier.h"
#include "exec/app/bench/bench_loc.h"

#include "exec/app/bench/bench_explore.h"
#include "exec/app/bench/bench_nav.h"
#include "exec/app/bench/bench_places.h"
#include "exec/app/bench/bench_scan_match.h"
#include "exec/app/cli/command.h"
#include "exec/app/stack/task_params.h"

namespace toponav::app::cli {
namespace {

// A benchmark that fills a JSON document and returns an exit code.
template <typename Args>
int RunAndPrint(int (*bench)(const Args&, nlohmann::json*), const Args& args, bool json) {
  nlohmann::json result;
  const int code = bench(args, &result);
  if (code == 0) PrintJson(result, json);
  return code;
}

// A benchmark's options: its arguments, --json, and --config for those that run the stack.
template <typename Args>
struct BenchOptions {
  Args args;
  std::string config;
  bool json = false;
};

// Adds the subcommand with its --json flag.
template <typename Args>
CLI::App* AddBench(CLI::App* bench, const char* name, const char* what,
                   const std::shared_ptr<BenchOptions<Args>>& o) {
  CLI::App* sub = bench->add_subcommand(name, what);
  sub->add_flag("--json", o->json, "print one JSON document");
  return sub;
}

void AddBenchExec(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchExecArgs>>();
  CLI::App* sub = AddBench(bench, "exec", "executive: dispatch, wake-up, replay, memory", o);
  sub->add_option("--wakeups", o->args.wakeups, "wake-ups per sleep method");
  sub->add_option("--replay-s", o->args.replay_s, "simulated seconds to replay");
  sub->add_option("--long-run-s", o->args.long_run_s, "simulated seconds of the memory run");
  commands->Add(sub, [o] {
    PrintJson(bench::BenchExec(o->args), o->json);
    return 0;
  });
}

void AddBenchHal(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchHalArgs>>();
  CLI::App* sub = AddBench(bench, "hal", "device decoders and simulation speed", o);
  sub->add_option("--scenario", o->args.scenario, "scenario for the simulation speed");
  sub->add_option("--sim-s", o->args.sim_s, "simulated seconds per run");
  commands->Add(sub, [o] {
    PrintJson(bench::BenchHal(o->args), o->json);
    return 0;
  });
}

void AddBenchNav(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchNavArgs>>();
  CLI::App* sub = AddBench(bench, "nav", "navigation: reactive (chapter 2) vs A* + DWA", o);
  sub->add_option("--scenario", o->args.scenario, "scenario YAML");
  sub->add_option("--world", o->args.world, "world (BARN .world: the challenge's start/goal)");
  sub->add_option("--planner", o->args.planner, "reactive, astar-dwa or both")
      ->check(CLI::IsMember({"reactive", "astar-dwa", "both"}));
  sub->add_option("--config", o->config, "config YAML (default: built-in defaults)");
  sub->add_option("--out", o->args.out_dir, "folder for each planner's run");
  commands->Add(sub, [o] {
    if (!LoadOrDefault(o->config, &o->args.config)) return 2;
    if (o->args.scenario.empty() && o->args.world.empty()) {
      spdlog::error("bench nav: give --scenario or --world");
      return 2;
    }
    return RunAndPrint(bench::BenchNav, o->args, o->json);
  });
}

void AddBenchExplore(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchExploreArgs>>();
  auto start = std::make_shared<std::vector<double>>();
  CLI::App* sub = AddBench(bench, "explore",
                           "exploration from nothing: vantage points (chapter 3) vs frontiers", o);
  sub->add_option("--scenario", o->args.scenario, "scenario YAML (its world and start)");
  sub->add_option("--world", o->args.world, "world: map_server .yaml, Moving AI .map, BARN .world");
  sub->add_option("--start", *start, "start pose X,Y,YAW (world frame)")
      ->delimiter(',')
      ->expected(3);
  sub->add_option("--starts", o->args.starts,
                  "with --world: this many starts spread over the world (1-4), each run")
      ->check(CLI::Range(1, 4));
  sub->add_option("--method", o->args.method, "vantage, frontier or both")
      ->check(CLI::IsMember({"vantage", "frontier", "both"}));
  sub->add_option("--config", o->config, "config YAML (default: built-in defaults)");
  sub->add_option("--out", o->args.out_dir, "folder for each method's run");
  commands->Add(sub, [o, start] {
    if (!LoadOrDefault(o->config, &o->args.config)) return 2;
    if (o->args.scenario.empty() && o->args.world.empty()) {
      spdlog::error("bench explore: give --scenario or --world");
      return 2;
    }
    if (start->size() == 3) {
      for (double v : *start) {
        if (!std::isfinite(v)) {
          spdlog::error("bench explore: --start: not a finite number");
          return 2;
        }
      }
      o->args.has_start = true;
      o->args.start = {(*start)[0], (*start)[1], (*start)[2]};
    }
    return RunAndPrint(bench::BenchExplore, o->args, o->json);
  });
}

void AddBenchPlaces(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchPlacesArgs>>();
  CLI::App* sub =
      AddBench(bench, "places",
               "place detection, recognition and learning (appendix D) on a labelled floor", o);
  sub->add_option("--world", o->args.world, "floor map: map_server .yaml")->required();
  sub->add_option("--labels", o->args.labels, "labels.json: the rooms' polygons")->required();
  CLI::Option* topomap =
      sub->add_option("--topomap", o->args.topomap, "nodes.dat: a real robot's node sequence");
  CLI::Option* explore =
      sub->add_flag("--explore", o->args.explore,
                    "explore the floor from nothing instead, and score the places learned online "
                    "on the robot's own appearance stream");
  topomap->excludes(explore);
  explore->excludes(topomap);
  auto start = std::make_shared<std::vector<double>>();
  sub->add_option("--start", *start, "with --explore: start pose X,Y,YAW (world frame)")
      ->delimiter(',')
      ->expected(3);
  sub->add_option("--out", o->args.out_dir, "with --explore: the exploration's run folder");
  sub->add_option("--png", o->args.png, "write the tour coloured by place");
  sub->add_option("--frames-csv", o->args.frames_csv,
                  "write each node's true room, feature steps and visual connectivity (CSV, for "
                  "tuning)");
  sub->add_option("--seed", o->args.seed, "seed of the rooms' paint and the pixel noise");
  sub->add_option("--config", o->config, "config YAML (default: built-in defaults)");
  commands->Add(sub, [o, start] {
    if (!LoadOrDefault(o->config, &o->args.config)) return 2;
    if (o->args.topomap.empty() && !o->args.explore) {
      spdlog::error("bench places: give --topomap NODES.dat or --explore");
      return 2;
    }
    if (!start->empty()) {
      for (int i = 0; i < 3; ++i) {
        if (!std::isfinite((*start)[static_cast<size_t>(i)])) {
          spdlog::error("bench places: --start: not a finite number");
          return 2;
        }
        o->args.start[i] = (*start)[static_cast<size_t>(i)];
      }
      o->args.has_start = true;
    }
    return RunAndPrint(bench::BenchPlaces, o->args, o->json);
  });
}

void AddBenchLoc(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchLocArgs>>();
  CLI::App* sub =
      AddBench(bench, "loc", "localization, thesis protocol in simulation (section 4.5)", o);
  sub->add_option("--scenario", o->args.scenario, "scenario whose tour carries the nodes");
  sub->add_option("--world", o->args.world, "with --map: the world (instead of --scenario)");
  sub->add_option("--map", o->args.map,
                  "the nodes of this saved map (--mission explore --save-map) instead of the "
                  "survey at known poses");
  sub->add_option("--config", o->config, "config YAML (default: built-in defaults)");
  sub->add_option("--spacing-m", o->args.spacing_m, "reference node spacing (0.2)");
  sub->add_option("--perturb-m", o->args.perturb_m, "laser guess perturbation (m)");
  sub->add_option("--perturb-rad", o->args.perturb_rad, "laser guess perturbation (rad)");
  sub->add_option("--seed", o->args.seed, "seed");
  commands->Add(sub, [o] {
    if (!LoadOrDefault(o->config, &o->args.config)) return 2;
    return RunAndPrint(bench::BenchLoc, o->args, o->json);
  });
}

void AddBenchEkf(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchEkfArgs>>();
  CLI::App* sub = AddBench(bench, "ekf", "the pose EKF on a ROS 1 bag (odometry + IMU)", o);
  sub->add_option("--bag", o->args.bag, "ROS 1 bag")->required();
  sub->add_option("--expect", o->args.expect, "reference end position X Y")->expected(2);
  sub->add_option("--reacquire-after", o->args.reacquire_after,
                  "consecutive gated absolute headings before re-acquiring (0: never; 25)")
      ->check(CLI::Range(0, 100000));
  sub->add_option("--config", o->config, "config YAML: localization.ekf_* (default: built-in)");
  sub->add_option("--imu-mount-rpy", o->args.imu_mount_rpy_rad,
                  "the IMU frame's rotation in the base frame: ROLL PITCH YAW (rad; default: the "
                  "bag's tf, else none)")
      ->expected(3);
  sub->add_option("--trace-csv", o->args.trace_csv, "write each step's inputs and estimate here");
  commands->Add(sub, [o] {
    Config config;
    if (!LoadOrDefault(o->config, &config)) return 2;
    o->args.ekf = EkfParamsFrom(config);
    return RunAndPrint(bench::BenchEkf, o->args, o->json);
  });
}

void AddBenchScanMatch(CLI::App* bench, Commands* commands) {
  auto o = std::make_shared<BenchOptions<bench::BenchScanMatchArgs>>();
  bench::BenchScanMatchArgs& a = o->args;
  CLI::App* sub = AddBench(bench, "scan-match", "laser pose correction vs PCL ICP on logs", o);
  sub->add_option("--carmen", a.carmen, "CARMEN log (.log or .log.gz)");
  sub->add_option("--breezyslam", a.breezyslam, "BreezySLAM exp.dat");
  sub->add_option("--gap", a.gap, "scans between the two of a pair (default 1)");
  sub->add_option("--perturb-m", a.perturb_m, "translation perturbation of the guess (m)");
  sub->add_option("--perturb-rad", a.perturb_rad, "heading perturbation of the guess (rad)");
  sub->add_option("--seed", a.seed, "seed of the perturbations");
  sub->add_option("--max-pairs", a.max_pairs, "at most this many pairs (0: all)");
  sub->add_option("--relations", a.relations, "relation file (Kuemmerle et al. 2009)");
  sub->add_option("--stamps", a.stamps, "JSON with the scans' absolute stamps");
  commands->Add(sub, [o] {
    if (o->args.carmen.empty() == o->args.breezyslam.empty()) {
      spdlog::error("bench scan-match: give one of --carmen or --breezyslam");
      return 2;
    }
    return RunAndPrint(bench::BenchScanMatch, o->args, o->json);
  });
}

void AddBenchHier(CLI::App* bench, Commands* commands) {
  auto a = std::make_shared<bench::HierBenchArgs>();
  CLI::App* sub =
      bench->add_subcommand("hier", "hierarchical route search against Dijkstra and A*");
  sub->add_option("--gr", a->gr, "DIMACS .gr arcs");
  sub->add_option("--co", a->co, "DIMACS .co coordinates");
  sub->add_option("--places", a->places, "place file (node_id place_id)");
  sub->add_option("--queries", a->queries, "query file (FROM TO per line)");
  sub->add_option("--random", a->random, "random queries (default 100)");
  sub->add_option("--seed", a->seed, "seed of the random queries and generated graph");
  sub->add_option("--movingai", a->movingai, "Moving AI .map grid");
  sub->add_option("--scen", a->scen, "Moving AI .scen problems");
  sub->add_option("--generate", a->generate, "generate an indoor graph of N nodes")
      ->check(CLI::Range(100, 20'000'000));
  sub->add_flag("--json", a->json, "one-line JSON");
  sub->add_option("--png", a->png_dir, "folder for dendrogram.png and levels.png");
  sub->add_option("--criterion", a->criterion,
                  "SLINK level cut: fifth (|L|/5), third (|L|/3, default), sqrt (sqrt|L|)")
      ->check(CLI::IsMember({"fifth", "third", "sqrt"}));
  sub->add_option("--factor", a->factor,
                  "certified search: every route within this factor of optimal (default 1.05)")
      ->check(FiniteNumber(1.0, /*lo_open=*/false, 100.0, "factor", "[1, 100]", "F"));
  sub->add_option(
         "--landmarks", a->landmarks,
         "certified search: landmarks of its lower bound (default: 16, fewer on big graphs)")
      ->check(CLI::Range(0, 64));
  commands->Add(sub, [a] { return bench::BenchHierCommand(*a); });
}

}  // namespace

void AddBenchCommands(CLI::App& app, Commands* commands) {
  CLI::App* bench = app.add_subcommand("bench", "benchmarks (JSON with --json)");
  bench->require_subcommand(1);
  AddBenchExec(bench, commands);
  AddBenchHal(bench, commands);
  AddBenchNav(bench, commands);
  AddBenchExplore(bench, commands);
  AddBenchPlaces(bench, commands);
  AddBenchLoc(bench, commands);
  AddBenchEkf(bench, commands);
  AddBenchScanMatch(bench, commands);
  AddBenchHier(bench, commands);
}

}  // namespace toponav::app::cli
