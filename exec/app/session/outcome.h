// How a run ended, said the same way by `sim` and `run`: summary.json's `outcome` and
// `end_reason`, the last line printed, and the process's exit code (docs/outputs.md, docs/cli.md
// "Exit codes"). A run lists every problem it met (`problems`); the outcome is the gravest:
//
//   outcome        exit  when
//   completed         0  the mission did what it was asked (every goal arrived, the exploration
//                        ended on its own, the hold lasted the time asked)
//   interrupted     130  SIGINT (Ctrl-C): the base stopped, every file written
//   terminated  143/129  SIGTERM (systemd's stop) / SIGHUP: the same
//   device_lost       1  a device was lost and not back at the end of a robot run
//   not_localized     1  a map run whose localization never fused a fix, was degraded at the
//                        end, or whose global start was rejected
//   goal_failed       1  a goal ended without arriving (no progress, blocked, no route)
//   time_limit        1  the run's time limit came before the mission was done
//   save_failed       1  the map could not be saved (the previous map file is untouched)
//   log_failed        1  recording stopped (disk full, I/O error): the log holds what came first
//   (summary.json itself cannot be written: the outcome goes to stderr, exit 74)
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace toponav::app {

// In order of gravity: a run's outcome is the gravest of its problems.
enum class Outcome {
  kCompleted,
  kLogFailed,
  kSaveFailed,
  kTimeLimit,
  kGoalFailed,
  kNotLocalized,
  kDeviceLost,
  kTerminated,
  kInterrupted,
};

const char* OutcomeName(Outcome o);

// The exit code when summary.json could not be written (sysexits' EX_IOERR).
inline constexpr int kExitOutputsLost = 74;

class RunOutcome {
 public:
  // A problem, in words (the first of the gravest kind becomes end_reason).
  void Add(Outcome kind, std::string reason);
  // The run was ended by `signal` (SIGINT, SIGTERM, SIGHUP): outcome interrupted or terminated.
  void Signal(int signal);
  // When nothing went wrong: what the run did, e.g. "every goal arrived (8/8)".
  void Done(std::string what) { done_ = std::move(what); }

  Outcome outcome() const { return worst_; }
  std::string end_reason() const;
  int exit_code() const;
  bool ok() const { return worst_ == Outcome::kCompleted; }
  // summary.json's `outcome`, `end_reason`, `exit_code` and `problems`.
  void AddTo(nlohmann::json* summary) const;
  // The last line a run prints: "outcome: goal_failed (exit 1): goal 2 of 8: no progress"; with
  // kExitOutputsLost, "(exit 74: summary.json not written)".
  std::string Line(int exit_code = -1) const;

 private:
  Outcome worst_ = Outcome::kCompleted;
  int signal_ = 0;
  std::string done_ = "the run ended";
  std::vector<std::pair<Outcome, std::string>> problems_;
};

}  // namespace toponav::app
