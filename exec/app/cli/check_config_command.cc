// `toponav check-config F [--scenario S] [--describe]`: validates a config file and the very task
// table the stack will run with it, as `run` (no scenario) or as `sim --scenario S` builds it: the
// rows present for that shape, the config's overrides, the schedulability of every frame and the
// wiring (every channel read has a writer); --describe prints that wiring (data_flow.h).
// `--list-keys [--markdown]`: every config key (docs/configuration.md); `--describe --markdown`:
// every row's data flow (the table of docs/architecture.md).
#include <iostream>

#include "exec/app/cli/command.h"
#include "exec/app/config/config_fields.h"
#include "exec/app/session/session.h"
#include "exec/app/stack/data_flow.h"
#include "exec/app/stack/task_table.h"
#include "exec/task_stats.h"

namespace toponav::app::cli {
namespace {

int CheckConfig(const std::string& path, const std::string& scenario_path, bool describe) {
  Config config;
  exec::Status s = LoadConfig(path, &config);
  if (!s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  // `run` has no goals and no map. `sim` drives the scenario's goals on odometry; its mission
  // explores (`mission: {kind: explore}`), or localizes on a saved map and routes over it
  // (`kind: map`).
  StackShape shape = ShapeFor(config, 0, false, false);
  if (!scenario_path.empty()) {
    // The world and scenario exactly as `sim` prepares them (and refuses them).
    SimArgs sim;
    sim.config = config;
    sim.scenario_path = scenario_path;
    hal::sim::Scenario scenario;
    hal::sim::World world;
    if (s = PrepareSimWorld(sim, &scenario, &world); !s.ok()) {
      std::cerr << s.message() << "\n";
      return 2;
    }
    const hal::sim::ScenarioMission& m = scenario.mission;
    const bool on_map = m.present && m.kind == "map";
    const bool explore = m.present && m.kind == "explore";
    shape = ShapeFor(config, on_map ? 1 : scenario.goals.size(), on_map, on_map, explore);
  }
  std::vector<exec::TaskSpec> table = TaskTableFor(shape);
  // An override names its own file and line.
  if (s = ApplyTaskOverrides(config, &table); !s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  s = exec::CheckSchedulable(table, config.executive.frame_ms, config.executive.budget_margin);
  std::vector<RowFlow> flow;
  if (s.ok()) s = DescribeFlow(config, shape, table, &flow);
  if (!s.ok()) {
    std::cerr << path << ": " << s.message() << UnschedulableHint(config, s.message()) << "\n";
    return 2;
  }
  std::cout << path << ": ok"
            << (scenario_path.empty() ? " (as run)" : " (as sim with " + scenario_path + ")")
            << "\n"
            << (describe ? FormatFlow(flow) : exec::FormatTaskTable(table));
  return 0;
}

}  // namespace

void AddCheckConfigCommand(CLI::App& app, Commands* commands) {
  struct Options {
    std::string path, scenario;
    bool list_keys = false, markdown = false, describe = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* check = app.add_subcommand("check-config", "validate a config file and its task table");
  check->add_option("file", o->path, "config YAML");
  check->add_option("--scenario", o->scenario,
                    "check the table `sim --scenario S` runs (default: the table `run` runs)");
  check->add_flag("--describe", o->describe,
                  "print the data flow instead of the table: the channels each task provides and "
                  "subscribes, read from its wiring, with the tasks at the other end");
  check->add_flag("--list-keys", o->list_keys,
                  "print every key with its default, range, unit and meaning (no file needed)");
  check->add_flag("--markdown", o->markdown,
                  "with --list-keys: as docs/configuration.md (generated from it)");
  commands->Add(check, [o] {
    if (o->list_keys) {
      std::cout << FormatConfigKeys(o->markdown);
      return 0;
    }
    if (o->describe && o->markdown && o->path.empty()) {
      std::vector<RowFlow> flow;
      if (exec::Status s = DescribeEveryRow(&flow); !s.ok()) {
        std::cerr << "check-config: " << s.message() << "\n";
        return 1;
      }
      std::cout << FormatFlowTable(flow);
      return 0;
    }
    if (o->path.empty()) {
      std::cerr << "check-config: a config file is needed (or --list-keys, or --describe "
                   "--markdown)\n";
      return 2;
    }
    return CheckConfig(o->path, o->scenario, o->describe);
  });
}

}  // namespace toponav::app::cli
