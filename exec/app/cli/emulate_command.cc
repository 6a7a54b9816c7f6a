// `toponav emulate [--dir D] [--scenario S] [--duration-s N] [--config F]`: the simulated robot
// behind pseudo-terminals, in real time, for `toponav run` without the robot.
#include "exec/app/cli/command.h"
#include "exec/app/session/emulate.h"

namespace toponav::app::cli {

void AddEmulateCommand(CLI::App& app, Commands* commands) {
  auto o = std::make_shared<Configured<EmulateArgs>>();
  CLI::App* emulate =
      app.add_subcommand("emulate", "the simulated robot behind pseudo-terminals, in real time");
  emulate->add_option("--dir", o->args.dir,
                      "folder for the device links (kobuki, laser_front, laser_rear)");
  emulate->add_option("--scenario", o->args.scenario_path,
                      "scenario YAML (default: an empty room)");
  emulate->add_option("--duration-s", o->args.duration_s, "seconds to run")->check(Seconds(1e7));
  emulate->add_option("--config", o->config_path, "config YAML (seed, frame)");
  commands->Add(emulate, RunConfigured(o, [](const EmulateArgs& a) { return RunEmulator(a); }));
}

}  // namespace toponav::app::cli
