// `toponav run --config F [--duration-s N] [--out DIR] [--record]`: the robot, on its devices.
#include "exec/app/cli/command.h"
#include "exec/app/session/session.h"

namespace toponav::app::cli {

void AddRunCommand(CLI::App& app, Commands* commands) {
  auto o = std::make_shared<Configured<RunArgs>>();
  CLI::App* run = app.add_subcommand("run", "run the robot (devices from the config)");
  run->add_option("--config", o->config_path, "robot config YAML")->required();
  run->add_option("--duration-s", o->args.duration_s,
                  "stop after N seconds (default: until Ctrl-C)")
      ->check(Seconds(1e7));
  run->add_option("--out", o->args.out_dir, "output folder for summary.json, run.png, run.bag");
  run->add_flag("--record", o->args.record, "record a ROS 1 bag (DIR/run.bag)");
  commands->Add(run, RunConfigured(o, [](const RunArgs& a) { return RunRobot(a).exit_code; }));
}

}  // namespace toponav::app::cli
