#include "exec/task_table.h"

#include <numeric>
#include <set>
#include <sstream>

namespace toponav::exec {

const char* ToString(Criticality c) {
  switch (c) {
    case Criticality::kCritical:
      return "critical";
    case Criticality::kNormal:
      return "normal";
    case Criticality::kBackground:
      return "background";
  }
  return "unknown";
}

const char* ToString(OverloadPolicy p) {
  switch (p) {
    case OverloadPolicy::kRunLate:
      return "run_late";
    case OverloadPolicy::kSkipNext:
      return "skip_next";
    case OverloadPolicy::kDegrade:
      return "degrade";
  }
  return "unknown";
}

std::optional<Criticality> ParseCriticality(std::string_view text) {
  for (Criticality c : {Criticality::kCritical, Criticality::kNormal, Criticality::kBackground}) {
    if (text == ToString(c)) return c;
  }
  return std::nullopt;
}

std::optional<OverloadPolicy> ParseOverloadPolicy(std::string_view text) {
  for (OverloadPolicy p :
       {OverloadPolicy::kRunLate, OverloadPolicy::kSkipNext, OverloadPolicy::kDegrade}) {
    if (text == ToString(p)) return p;
  }
  return std::nullopt;
}

bool IsReleased(const TaskSpec& spec, int frame_ms, int64_t frame) {
  const int64_t period = spec.period_ms / frame_ms;
  const int64_t offset = spec.offset_ms / frame_ms;
  return frame >= offset && (frame - offset) % period == 0;
}

Status CheckSchedulable(const std::vector<TaskSpec>& table, int frame_ms, double margin) {
  if (frame_ms <= 0) return Status::Error("frame_ms must be > 0");
  std::set<std::string> names;
  int64_t hyper = 1;
  for (const TaskSpec& t : table) {
    if (!names.insert(t.name).second) return Status::Error("task '" + t.name + "' is listed twice");
    if (t.period_ms <= 0 || t.period_ms % frame_ms != 0) {
      return Status::Error("task '" + t.name + "': period_ms " + std::to_string(t.period_ms) +
                           " is not a positive multiple of the " + std::to_string(frame_ms) +
                           " ms frame");
    }
    if (t.offset_ms < 0 || t.offset_ms % frame_ms != 0 || t.offset_ms >= t.period_ms) {
      return Status::Error("task '" + t.name + "': offset_ms " + std::to_string(t.offset_ms) +
                           " must be a multiple of the frame in [0, period_ms)");
    }
    if (t.budget_us <= 0) return Status::Error("task '" + t.name + "': budget_us must be > 0");
    hyper = std::lcm(hyper, static_cast<int64_t>(t.period_ms / frame_ms));
  }
  const double capacity_us = frame_ms * 1000.0 * (1.0 - margin);
  // Offsets are below the period, so frames [max_offset, max_offset + hyper) cover every pattern.
  int64_t max_offset = 0;
  for (const TaskSpec& t : table)
    max_offset = std::max<int64_t>(max_offset, t.offset_ms / frame_ms);
  for (int64_t frame = 0; frame < max_offset + hyper; ++frame) {
    int64_t sum_us = 0;
    std::ostringstream who;
    for (const TaskSpec& t : table) {
      if (!IsReleased(t, frame_ms, frame)) continue;
      sum_us += t.budget_us;
      who << (sum_us == t.budget_us ? "" : ", ") << t.name << " " << t.budget_us << " us";
    }
    if (static_cast<double>(sum_us) > capacity_us) {
      std::ostringstream msg;
      msg << "unschedulable: frame " << frame << " (t = " << frame * frame_ms << " ms) needs "
          << sum_us << " us but a " << frame_ms << " ms frame with margin " << margin << " allows "
          << static_cast<int64_t>(capacity_us) << " us; tasks released: " << who.str();
      return Status::Error(msg.str());
    }
  }
  return Status::Ok();
}

}  // namespace toponav::exec
