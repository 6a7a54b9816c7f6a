// The command line: one file per subcommand under cli/, each with its options, its registration
// and its run. main.cc only builds the CLI11 app, registers them and dispatches. Exit codes: 0
// success, 1 the job failed, 2 bad input.
#pragma once

#include <CLI/CLI.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>
#include "exec/app/session/session.h"

#include "algorithms/geometry/pose2d.h"
#include "exec/app/config/config.h"

namespace toponav::app::cli {

// Every --help ends with the exit codes and the outcomes (session/outcome.h).
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 the mission was done; 1 it ran but failed (outcome goal_failed, time_limit,\n"
    "not_localized, device_lost, save_failed or log_failed in summary.json); 2 bad input (the\n"
    "message names the file and the line, key or offset); 74 summary.json could not be written\n"
    "(the outcome is on stderr); 130 SIGINT, 143 SIGTERM, 129 SIGHUP (outcome interrupted or\n"
    "terminated: the base stopped, every file written).";

// The parsed subcommand's action.
class Commands {
 public:
  // `run` is called when `sub` was parsed; it returns the exit code.
  void Add(CLI::App* sub, std::function<int()> run);
  // Runs the parsed subcommand (2 when none was).
  int RunParsed() const;

 private:
  std::vector<std::pair<CLI::App*, std::function<int()>>> entries_;
};

// The one stop flag of the process: SIGINT, SIGTERM and SIGHUP set it once InstallStopSignals
// ran, and StopSignal holds the first of them (the run's outcome names it). The long-running
// commands (run, sim, emulate) install it and pass the flag down; the others keep the default
// action, so Ctrl-C ends them at once.
std::atomic<bool>* StopFlag();
std::atomic<int>* StopSignal();
// The process's command line (main sets it), for the output folder's lock.
void SetCommandLine(std::string line);
const std::string& CommandLineText();

// The claim on --out DIR (session/output_folder.h) that `sim` and `run` hold for the whole run:
// a folder in use or holding an earlier run's outputs is refused (exit 2).
// --overwrite, --verbose and --record-if-space: the options `sim` and `run` share.
void AddOutputOptions(CLI::App* app, bool* overwrite, bool* verbose, bool* record_if_space);
int RunInOutputFolder(const std::string& out_dir, bool overwrite, const std::function<int()>& run);
void InstallStopSignals();

// A duration option: a finite number of seconds in (0, max_s] (CLI11's Range lets NaN through).
CLI::Validator Seconds(double max_s);
// A finite number in [lo, hi] ((lo, hi] with lo_open); the message names `what` and `range`.
CLI::Validator FiniteNumber(double lo, bool lo_open, double hi, const std::string& what,
                            const std::string& range, const std::string& label);

// A pose option, X,Y,YAW (m, m, rad), each a finite number: sets *pose and *given.
CLI::Option* AddPoseOption(CLI::App* app, const std::string& name, const std::string& help,
                           algorithms::Pose2d* pose, bool* given);

// --ros (and, with `speed`, --speed F): the ROS 1 bridge (session.h, RosArgs).
void AddRosOptions(CLI::App* app, RosArgs* args, bool speed);

// Loads `path` into *config, or keeps the built-in defaults when `path` is empty. Prints the
// error; false on failure.
bool LoadOrDefault(const std::string& path, Config* config);
// Prints `result` on stdout, on one line when `one_line`.
void PrintJson(const nlohmann::json& result, bool one_line);

// A long-running command's options: --config and the session's arguments. RunConfigured loads
// the config (the defaults when none is given), installs the stop signals and hands the flag to
// the arguments before `run`.
template <typename Args>
struct Configured {
  std::string config_path;
  Args args;
};
template <typename Args, typename Run>
std::function<int()> RunConfigured(std::shared_ptr<Configured<Args>> o, Run run) {
  return [o, run] {
    if (!LoadOrDefault(o->config_path, &o->args.config)) return 2;
    InstallStopSignals();
    o->args.stop = StopFlag();
    o->args.stop_signal = StopSignal();
    o->args.command = CommandLineText();
    return run(o->args);
  };
}

void AddRunCommand(CLI::App& app, Commands* commands);
void AddSimCommand(CLI::App& app, Commands* commands);
void AddReplayCommand(CLI::App& app, Commands* commands);
void AddEmulateCommand(CLI::App& app, Commands* commands);
void AddCheckConfigCommand(CLI::App& app, Commands* commands);
void AddDecodeCommand(CLI::App& app, Commands* commands);
void AddGenGraphCommand(CLI::App& app, Commands* commands);
void AddRouteCommand(CLI::App& app, Commands* commands);
void AddMapCommand(CLI::App& app, Commands* commands);
// `bench` and its subcommands (exec, hal, nav, loc, ekf, scan-match, hier).
void AddBenchCommands(CLI::App& app, Commands* commands);

}  // namespace toponav::app::cli
