// toponav: the single composition root (design.md). Parses the command line, loads the config,
// picks backends, builds the tasks and starts the schedule. Exit codes: 0 success, 1 the job
// failed, 2 bad input.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>
#include <iostream>

#include "exec/app/bench_ekf.h"
#include "exec/app/bench_exec.h"
#include "exec/app/bench_hal.h"
#include "exec/app/bench_loc.h"
#include "exec/app/bench_nav.h"
#include "exec/app/bench_scan_match.h"
#include "exec/app/config.h"
#include "exec/app/decode.h"
#include "exec/app/emulate.h"
#include "exec/app/hier_cli.h"
#include "exec/app/robot_stack.h"
#include "exec/app/session.h"
#include "exec/task_table.h"

namespace {

using toponav::app::Config;

// Loads --config if given, else the built-in defaults. Prints errors; false on failure.
bool LoadOrDefault(const std::string& path, Config* config) {
  if (path.empty()) return true;
  toponav::exec::Status s = toponav::app::LoadConfig(path, config);
  if (!s.ok()) std::cerr << s.message() << "\n";
  return s.ok();
}

int CheckConfig(const std::string& path) {
  Config config;
  toponav::exec::Status s = toponav::app::LoadConfig(path, &config);
  if (!s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  std::vector<toponav::exec::TaskSpec> table =
      toponav::app::DefaultTaskTable(config.devices.lasers_enabled, config.devices.camera_enabled);
  s = toponav::app::ApplyTaskOverrides(config, &table);
  if (s.ok()) {
    s = toponav::exec::CheckSchedulable(table, config.executive.frame_ms,
                                        config.executive.budget_margin);
  }
  if (!s.ok()) {
    std::cerr << path << ": " << s.message() << "\n";
    return 2;
  }
  std::cout << path << ": ok\n" << toponav::exec::FormatTaskTable(table);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"toponav: robot executive and topological navigation for a TurtleBot Kobuki"};
  app.require_subcommand(1);

  std::string config_path;
  std::string out_dir = "out";
  double duration_s = -1.0;
  bool record = false;

  auto* run = app.add_subcommand("run", "run the robot (devices from the config)");
  run->add_option("--config", config_path, "robot config YAML")->required();
  run->add_option("--duration-s", duration_s, "stop after N seconds (default: until Ctrl-C)");
  run->add_option("--out", out_dir, "output folder for summary.json, run.png, run.bag");
  run->add_flag("--record", record, "record a ROS 1 bag (DIR/run.bag)");

  auto* sim = app.add_subcommand("sim", "run the whole stack on the simulated robot");
  std::string world_path;
  std::string scenario_path;
  sim->add_option("--config", config_path, "config YAML (default: built-in defaults)");
  sim->add_option("--world", world_path, "world: map_server .yaml, Moving AI .map, BARN .world");
  sim->add_option("--scenario", scenario_path, "scenario YAML (start, goals, obstacles, faults)");
  sim->add_option("--out", out_dir, "output folder for summary.json, run.png, run.bag");
  sim->add_option("--duration-s", duration_s, "simulated seconds (default: sim.duration_s)");
  sim->add_flag("--record", record, "record a ROS 1 bag (DIR/run.bag)");

  std::string log_path;
  bool verify = false;
  auto* replay = app.add_subcommand("replay", "re-run the stack from a recorded log");
  replay->add_option("log", log_path, "recorded run.bag")->required();
  replay->add_flag("--verify", verify, "exit 1 unless every frame's channel hashes match");

  auto* bench = app.add_subcommand("bench", "benchmarks (JSON with --json)");
  bench->require_subcommand(1);
  bool json = false;
  toponav::app::BenchExecArgs bench_exec_args;
  auto* bench_exec = bench->add_subcommand("exec", "executive: dispatch, wake-up, replay, memory");
  bench_exec->add_flag("--json", json, "print one JSON document");
  bench_exec->add_option("--wakeups", bench_exec_args.wakeups, "wake-ups per sleep method");
  bench_exec->add_option("--replay-s", bench_exec_args.replay_s, "simulated seconds to replay");
  bench_exec->add_option("--long-run-s", bench_exec_args.long_run_s,
                         "simulated seconds of the memory run");

  std::string decode_kind;
  std::string decode_path;
  auto* decode =
      app.add_subcommand("decode", "print a raw Kobuki or SCIP 2.0 capture as JSON lines");
  decode->add_option("protocol", decode_kind, "kobuki or scip")
      ->required()
      ->check(CLI::IsMember({"kobuki", "scip"}));
  decode->add_option("file", decode_path, "raw byte capture")->required();

  toponav::app::BenchNavArgs nav_args;
  std::string nav_config;
  auto* bench_nav = bench->add_subcommand("nav", "navigation: reactive (chapter 2) vs A* + DWA");
  bench_nav->add_flag("--json", json, "print one JSON document");
  bench_nav->add_option("--scenario", nav_args.scenario, "scenario YAML");
  bench_nav->add_option("--world", nav_args.world,
                        "world (BARN .world: the challenge's start/goal)");
  bench_nav->add_option("--planner", nav_args.planner, "reactive, astar-dwa or both")
      ->check(CLI::IsMember({"reactive", "astar-dwa", "both"}));
  bench_nav->add_option("--config", nav_config, "config YAML (default: built-in defaults)");
  bench_nav->add_option("--out", nav_args.out_dir, "folder for each planner's run");
  toponav::app::BenchLocArgs loc_args;
  std::string loc_config;
  auto* bench_loc =
      bench->add_subcommand("loc", "localization, thesis protocol in simulation (section 4.5)");
  bench_loc->add_flag("--json", json, "print one JSON document");
  bench_loc->add_option("--scenario", loc_args.scenario, "scenario whose tour carries the nodes")
      ->required();
  bench_loc->add_option("--config", loc_config, "config YAML (default: built-in defaults)");
  bench_loc->add_option("--spacing-m", loc_args.spacing_m, "reference node spacing (0.2)");
  bench_loc->add_option("--perturb-m", loc_args.perturb_m, "laser guess perturbation (m)");
  bench_loc->add_option("--perturb-rad", loc_args.perturb_rad, "laser guess perturbation (rad)");
  bench_loc->add_option("--seed", loc_args.seed, "seed");
  toponav::app::BenchEkfArgs ekf_args;
  auto* bench_ekf = bench->add_subcommand("ekf", "the pose EKF on a ROS 1 bag (odometry + IMU)");
  bench_ekf->add_flag("--json", json, "print one JSON document");
  bench_ekf->add_option("--bag", ekf_args.bag, "ROS 1 bag")->required();
  bench_ekf->add_option("--expect", ekf_args.expect, "reference end position X Y")->expected(2);
  toponav::app::BenchScanMatchArgs sm;
  auto* bench_sm = bench->add_subcommand("scan-match", "laser pose correction vs PCL ICP on logs");
  bench_sm->add_flag("--json", json, "print one JSON document");
  bench_sm->add_option("--carmen", sm.carmen, "CARMEN log (.log or .log.gz)");
  bench_sm->add_option("--breezyslam", sm.breezyslam, "BreezySLAM exp.dat");
  bench_sm->add_option("--gap", sm.gap, "scans between the two of a pair (default 1)");
  bench_sm->add_option("--perturb-m", sm.perturb_m, "translation perturbation of the guess (m)");
  bench_sm->add_option("--perturb-rad", sm.perturb_rad, "heading perturbation of the guess (rad)");
  bench_sm->add_option("--seed", sm.seed, "seed of the perturbations");
  bench_sm->add_option("--max-pairs", sm.max_pairs, "at most this many pairs (0: all)");
  bench_sm->add_option("--relations", sm.relations, "relation file (Kuemmerle et al. 2009)");
  bench_sm->add_option("--stamps", sm.stamps, "JSON with the scans' absolute stamps");
  toponav::app::BenchHalArgs bench_hal_args;
  auto* bench_hal = bench->add_subcommand("hal", "device decoders and simulation speed");
  bench_hal->add_flag("--json", json, "print one JSON document");
  bench_hal->add_option("--scenario", bench_hal_args.scenario, "scenario for the simulation speed");
  bench_hal->add_option("--sim-s", bench_hal_args.sim_s, "simulated seconds per run");

  std::string emulate_dir = "emulated";
  std::string emulate_scenario;
  double emulate_s = 60.0;
  auto* emulate =
      app.add_subcommand("emulate", "the simulated robot behind pseudo-terminals, in real time");
  emulate->add_option("--dir", emulate_dir,
                      "folder for the device links (kobuki, laser_front, laser_rear)");
  emulate->add_option("--scenario", emulate_scenario, "scenario YAML (default: an empty room)");
  emulate->add_option("--duration-s", emulate_s, "seconds to run");
  emulate->add_option("--config", config_path, "config YAML (seed, frame)");

  toponav::app::HierBenchArgs hier;
  auto* bench_hier =
      bench->add_subcommand("hier", "hierarchical route search against Dijkstra and A*");
  bench_hier->add_option("--gr", hier.gr, "DIMACS .gr arcs");
  bench_hier->add_option("--co", hier.co, "DIMACS .co coordinates");
  bench_hier->add_option("--places", hier.places, "place file (node_id place_id)");
  bench_hier->add_option("--queries", hier.queries, "query file (FROM TO per line)");
  bench_hier->add_option("--random", hier.random, "random queries (default 100)");
  bench_hier->add_option("--seed", hier.seed, "seed of the random queries and generated graph");
  bench_hier->add_option("--movingai", hier.movingai, "Moving AI .map grid");
  bench_hier->add_option("--scen", hier.scen, "Moving AI .scen problems");
  bench_hier->add_option("--generate", hier.generate, "generate an indoor graph of N nodes");
  bench_hier->add_flag("--json", hier.json, "one-line JSON");
  bench_hier->add_option("--png", hier.png_dir, "folder for dendrogram.png and levels.png");
  bench_hier
      ->add_option("--criterion", hier.criterion,
                   "SLINK level cut: fifth (|L|/5), third (|L|/3, default), sqrt (sqrt|L|)")
      ->check(CLI::IsMember({"fifth", "third", "sqrt"}));

  int gen_nodes = 1459;
  uint64_t gen_seed = 1;
  std::string gen_out = "indoor";
  auto* gen = app.add_subcommand("gen-graph", "a COLD-like indoor graph in DIMACS files");
  gen->add_option("--nodes", gen_nodes, "about this many nodes (the thesis's graph: 1459)");
  gen->add_option("--seed", gen_seed, "seed");
  gen->add_option("--out", gen_out, "output stem: STEM.gr, STEM.co, STEM.places.txt");

  std::string r_gr, r_co, r_places, r_method = "rhps";
  int64_t r_from = 0, r_to = 0;
  bool r_json = false;
  auto* route = app.add_subcommand("route", "one route on a DIMACS graph with places");
  route->add_option("--gr", r_gr, "DIMACS .gr")->required();
  route->add_option("--co", r_co, "DIMACS .co");
  route->add_option("--places", r_places, "place file");
  route->add_option("--from", r_from, "start node id")->required();
  route->add_option("--to", r_to, "goal node id")->required();
  route->add_option("--method", r_method, "rhps, exact or dijkstra")
      ->check(CLI::IsMember({"rhps", "exact", "dijkstra"}));
  route->add_flag("--json", r_json, "JSON output");

  std::string check_path;
  auto* check = app.add_subcommand("check-config", "validate a config file and its task table");
  check->add_option("file", check_path, "config YAML")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  // Diagnostics go to stderr; stdout carries tables and JSON for other tools.
  spdlog::set_default_logger(spdlog::stderr_color_mt("toponav"));
  spdlog::set_pattern("[%l] %v");
  if (check->parsed()) return CheckConfig(check_path);
  if (decode->parsed()) {
    return decode_kind == "kobuki" ? toponav::app::DecodeKobukiFile(decode_path, std::cout)
                                   : toponav::app::DecodeScipFile(decode_path, std::cout);
  }
  if (replay->parsed()) {
    toponav::app::ReplayArgs args;
    args.log_path = log_path;
    args.verify = verify;
    return toponav::app::RunReplay(args).exit_code;
  }
  if (bench_hier->parsed()) return toponav::app::BenchHierCommand(hier);
  if (gen->parsed()) return toponav::app::GenGraphCommand(gen_nodes, gen_seed, gen_out);
  if (route->parsed()) {
    return toponav::app::RouteCommand(r_gr, r_co, r_places, r_from, r_to, r_method, r_json);
  }
  if (bench_loc->parsed()) {
    if (!LoadOrDefault(loc_config, &loc_args.config)) return 2;
    nlohmann::json result;
    const int code = toponav::app::BenchLoc(loc_args, &result);
    if (code != 0) return code;
    std::cout << (json ? result.dump() : result.dump(2)) << "\n";
    return 0;
  }
  if (bench_ekf->parsed()) {
    nlohmann::json result;
    const int code = toponav::app::BenchEkf(ekf_args, &result);
    if (code != 0) return code;
    std::cout << (json ? result.dump() : result.dump(2)) << "\n";
    return 0;
  }
  if (bench_sm->parsed()) {
    if (sm.carmen.empty() == sm.breezyslam.empty()) {
      spdlog::error("bench scan-match: give one of --carmen or --breezyslam");
      return 2;
    }
    nlohmann::json result;
    const int code = toponav::app::BenchScanMatch(sm, &result);
    if (code != 0) return code;
    std::cout << (json ? result.dump() : result.dump(2)) << "\n";
    return 0;
  }
  if (bench_nav->parsed()) {
    if (!LoadOrDefault(nav_config, &nav_args.config)) return 2;
    if (nav_args.scenario.empty() && nav_args.world.empty()) {
      spdlog::error("bench nav: give --scenario or --world");
      return 2;
    }
    nlohmann::json result;
    const int code = toponav::app::BenchNav(nav_args, &result);
    if (code != 0) return code;
    std::cout << (json ? result.dump() : result.dump(2)) << "\n";
    return 0;
  }
  if (bench_hal->parsed()) {
    const nlohmann::json result = toponav::app::BenchHal(bench_hal_args);
    std::cout << (json ? result.dump() : result.dump(2)) << "\n";
    return 0;
  }
  if (bench_exec->parsed()) {
    const nlohmann::json result = toponav::app::BenchExec(bench_exec_args);
    std::cout << (json ? result.dump() : result.dump(2)) << "\n";
    return 0;
  }
  Config config;
  if (!LoadOrDefault(config_path, &config)) return 2;
  if (emulate->parsed()) {
    toponav::app::EmulateArgs args;
    args.config = config;
    args.scenario_path = emulate_scenario;
    args.dir = emulate_dir;
    args.duration_s = emulate_s;
    return toponav::app::RunEmulator(args);
  }
  if (sim->parsed()) {
    toponav::app::SimArgs args;
    args.config = config;
    args.world_path = world_path;
    args.scenario_path = scenario_path;
    args.out_dir = out_dir;
    args.duration_s = duration_s;
    args.record = record;
    return toponav::app::RunSim(args).exit_code;
  }
  toponav::app::RunArgs args;
  args.config = config;
  args.out_dir = out_dir;
  args.duration_s = duration_s;
  args.record = record;
  return toponav::app::RunRobot(args).exit_code;
}
