#include "exec/app/session/outcome.h"

#include <csignal>

namespace toponav::app {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kLogFailed:
      return "log_failed";
    case Outcome::kSaveFailed:
      return "save_failed";
    case Outcome::kTimeLimit:
      return "time_limit";
    case Outcome::kGoalFailed:
      return "goal_failed";
    case Outcome::kNotLocalized:
      return "not_localized";
    case Outcome::kDeviceLost:
      return "device_lost";
    case Outcome::kTerminated:
      return "terminated";
    case Outcome::kInterrupted:
      return "interrupted";
  }
  return "?";
}

void RunOutcome::Add(Outcome kind, std::string reason) {
  if (kind > worst_) worst_ = kind;
  problems_.emplace_back(kind, std::move(reason));
}

void RunOutcome::Signal(int signal) {
  signal_ = signal;
  const char* name = signal == SIGINT    ? "SIGINT (Ctrl-C)"
                     : signal == SIGHUP  ? "SIGHUP"
                     : signal == SIGTERM ? "SIGTERM"
                                         : "a signal";
  Add(signal == SIGINT ? Outcome::kInterrupted : Outcome::kTerminated,
      std::string("stopped by ") + name + ": the base was stopped and the outputs written");
}

std::string RunOutcome::end_reason() const {
  for (const auto& [kind, reason] : problems_) {
    if (kind == worst_) return reason;
  }
  return done_;
}

int RunOutcome::exit_code() const {
  switch (worst_) {
    case Outcome::kCompleted:
      return 0;
    case Outcome::kInterrupted:
      return 128 + SIGINT;
    case Outcome::kTerminated:
      return 128 + (signal_ > 0 ? signal_ : SIGTERM);
    default:
      return 1;
  }
}

void RunOutcome::AddTo(nlohmann::json* summary) const {
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& [kind, reason] : problems_) {
    problems.push_back({{"outcome", OutcomeName(kind)}, {"reason", reason}});
  }
  (*summary)["outcome"] = OutcomeName(worst_);
  (*summary)["end_reason"] = end_reason();
  (*summary)["exit_code"] = exit_code();
  (*summary)["problems"] = problems;
}

std::string RunOutcome::Line(int exit_code) const {
  const int code = exit_code < 0 ? this->exit_code() : exit_code;
  const std::string note = code == kExitOutputsLost ? ": summary.json not written" : "";
  return std::string("outcome: ") + OutcomeName(worst_) + " (exit " + std::to_string(code) + note +
         "): " + end_reason();
}

}  // namespace toponav::app
