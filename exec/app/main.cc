// toponav: the single composition root (design.md). Registers the subcommands (cli/, one file
// each), parses the command line and runs the one that was given. Exit codes: 0 success, 1 the
// job failed, 2 bad input.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "exec/app/cli/command.h"
#include "exec/app/cli/suggest.h"
#include "exec/app/session/output_folder.h"

int main(int argc, char** argv) {
  namespace cli = toponav::app::cli;
  CLI::App app{"toponav: robot executive and topological navigation for a TurtleBot Kobuki"};
  app.name("toponav");
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("toponav ") + TOPONAV_VERSION);
  app.footer(cli::kExitCodesHelp);
  cli::SetCommandLine(toponav::app::CommandLine(argc, argv));
  cli::Commands commands;
  cli::AddRunCommand(app, &commands);
  cli::AddSimCommand(app, &commands);
  cli::AddReplayCommand(app, &commands);
  cli::AddBenchCommands(app, &commands);
  cli::AddDecodeCommand(app, &commands);
  cli::AddEmulateCommand(app, &commands);
  cli::AddGenGraphCommand(app, &commands);
  cli::AddRouteCommand(app, &commands);
  cli::AddMapCommand(app, &commands);
  cli::AddCheckConfigCommand(app, &commands);
  if (argc == 1) {  // a bare `toponav`: what it can do
    std::cout << app.help();
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // A mistyped subcommand or option: name the nearest one.
    const std::string hint = cli::Suggestions(app, app.remaining(true));
    if (hint.empty()) {
      const int code = app.exit(e);
      return code == 0 ? 0 : 2;
    }
    std::cerr << e.what() << "\n" << hint << "Run with --help for more information.\n";
    return 2;
  }
  // Diagnostics go to stderr; stdout carries tables and JSON for other tools.
  spdlog::set_default_logger(spdlog::stderr_color_mt("toponav"));
  spdlog::set_pattern("[%l] %v");
  return commands.RunParsed();
}
