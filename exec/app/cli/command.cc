#include "exec/app/cli/command.h"

#include <cmath>
#include <csignal>
#include <iostream>
#include <nlohmann/json.hpp>

#include <spdlog/spdlog.h>

#include "exec/app/session/output_folder.h"

namespace toponav::app::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_stop_signal{0};
void OnStopSignal(int signal) {
  int none = 0;
  g_stop_signal.compare_exchange_strong(none, signal);  // the first signal is the one reported
  g_stop.store(true);
}

}  // namespace

void Commands::Add(CLI::App* sub, std::function<int()> run) {
  entries_.emplace_back(sub, std::move(run));
}

int Commands::RunParsed() const {
  for (const auto& [sub, run] : entries_) {
    if (sub->parsed()) return run();
  }
  return 2;
}

std::atomic<bool>* StopFlag() { return &g_stop; }
std::atomic<int>* StopSignal() { return &g_stop_signal; }

namespace {
std::string& CommandLineStore() {
  static std::string line = "toponav";
  return line;
}
}  // namespace

void SetCommandLine(std::string line) { CommandLineStore() = std::move(line); }
const std::string& CommandLineText() { return CommandLineStore(); }

void AddOutputOptions(CLI::App* app, bool* overwrite, bool* verbose, bool* record_if_space) {
  app->add_flag("--overwrite", *overwrite,
                "--out may hold an earlier run's outputs: remove them first (without it such a "
                "folder is refused)");
  app->add_flag("--verbose", *verbose,
                "print the task table at the start and the per-task CPU table at the end (both "
                "are in summary.json either way)");
  app->add_flag("--record-if-space", *record_if_space,
                "with --record: when the disk lacks the room the log needs, run without recording "
                "(and say so) instead of refusing");
}

int RunInOutputFolder(const std::string& out_dir, bool overwrite, const std::function<int()>& run) {
  std::unique_ptr<OutputFolder> claim;
  const exec::Status s =
      OutputFolder::Claim(out_dir, {overwrite, CommandLineText(), RunOutputs()}, &claim);
  if (!s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  return run();
}

CLI::Validator FiniteNumber(double lo, bool lo_open, double hi, const std::string& what,
                            const std::string& range, const std::string& label) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0.0;
        try {
          size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "'" + text + "' is not a " + what;
        } catch (const std::exception&) {
          return "'" + text + "' is not a " + what;
        }
        if (!std::isfinite(v) || (lo_open ? v <= lo : v < lo) || v > hi) {
          return "'" + text + "' must be a finite " + what + " in " + range;
        }
        return "";
      },
      label);
}

CLI::Validator Seconds(double max_s) {
  return FiniteNumber(0.0, /*lo_open=*/true, max_s, "number of seconds",
                      "(0, " + std::to_string(static_cast<int64_t>(max_s)) + "]", "SECONDS");
}

void InstallStopSignals() {
  struct sigaction action {};
  action.sa_handler = OnStopSignal;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
  // A file over the process's size limit (ulimit -f) fails its write with EFBIG, like a full
  // disk, instead of killing the robot's executive; a closed pipe on stdout fails the write too.
  std::signal(SIGXFSZ, SIG_IGN);
  std::signal(SIGPIPE, SIG_IGN);
}

CLI::Option* AddPoseOption(CLI::App* app, const std::string& name, const std::string& help,
                           algorithms::Pose2d* pose, bool* given) {
  return app
      ->add_option_function<std::vector<double>>(
          name,
          [name, pose, given](const std::vector<double>& v) {
            for (double x : v) {
              if (!std::isfinite(x)) throw CLI::ValidationError(name, "not a finite number");
            }
            *pose = {v[0], v[1], v[2]};
            *given = true;
          },
          help + " (X,Y,YAW)")
      ->delimiter(',')
      ->expected(3);
}

void AddRosOptions(CLI::App* app, RosArgs* args, bool speed) {
  app->add_flag(
      "--ros", args->ros,
      "bridge to the ROS 1 master of ROS_MASTER_URI: scans, odometry, TF, maps, route "
      "and health out; /move_base_simple/goal and /initialpose in (docs/robot.md, \"ROS\")");
  if (speed) {
    app->add_option("--speed", args->speed,
                    "pace the run at F times the wall clock (default with --ros: 1; without: as "
                    "fast as it goes)")
        ->check(FiniteNumber(0.01, /*lo_open=*/false, 1000.0, "speed factor", "[0.01, 1000]", "F"));
  }
}

bool LoadOrDefault(const std::string& path, Config* config) {
  if (path.empty()) return true;
  const exec::Status s = LoadConfig(path, config);
  if (!s.ok()) std::cerr << s.message() << "\n";
  return s.ok();
}

void PrintJson(const nlohmann::json& result, bool one_line) {
  std::cout << (one_line ? result.dump() : result.dump(2)) << "\n";
}

}  // namespace toponav::app::cli
