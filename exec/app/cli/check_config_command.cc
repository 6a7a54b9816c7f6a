// `toponav check-config F`: validates a config file and the widest task table it can give (the
// controller it names, localization and the route planner when enabled), schedulability included.
#include <iostream>

#include "exec/app/cli/command.h"
#include "exec/app/stack/task_table.h"
#include "exec/task_stats.h"

namespace toponav::app::cli {
namespace {

int CheckConfig(const std::string& path) {
  Config config;
  exec::Status s = LoadConfig(path, &config);
  if (!s.ok()) {
    std::cerr << s.message() << "\n";
    return 2;
  }
  std::vector<exec::TaskSpec> table = TaskTableFor(WidestShape(config));
  s = ApplyTaskOverrides(config, &table);
  if (s.ok()) {
    s = exec::CheckSchedulable(table, config.executive.frame_ms, config.executive.budget_margin);
  }
  if (!s.ok()) {
    std::cerr << path << ": " << s.message() << "\n";
    return 2;
  }
  std::cout << path << ": ok\n" << exec::FormatTaskTable(table);
  return 0;
}

}  // namespace

void AddCheckConfigCommand(CLI::App& app, Commands* commands) {
  auto path = std::make_shared<std::string>();
  CLI::App* check = app.add_subcommand("check-config", "validate a config file and its task table");
  check->add_option("file", *path, "config YAML")->required();
  commands->Add(check, [path] { return CheckConfig(*path); });
}

}  // namespace toponav::app::cli
