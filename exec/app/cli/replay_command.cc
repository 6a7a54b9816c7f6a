// `toponav replay LOG [--verify]`: re-runs the stack from a recorded log.
#include "exec/app/cli/command.h"
#include "exec/app/session/session.h"

namespace toponav::app::cli {

void AddReplayCommand(CLI::App& app, Commands* commands) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* replay = app.add_subcommand("replay", "re-run the stack from a recorded log");
  replay->add_option("log", args->log_path, "recorded run.bag")->required();
  replay->add_flag("--verify", args->verify, "exit 1 unless every frame's channel hashes match");
  AddRosOptions(replay, args.get(), true);
  commands->Add(replay, [args] { return RunReplay(*args).exit_code; });
}

}  // namespace toponav::app::cli
