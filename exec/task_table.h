// The task table and the start-time schedulability check (design.md, "The executive").
//
// Release k of a task is at offset + k * period, both multiples of the minor frame. A table is
// schedulable when, in every frame of the hyperperiod, the budgets of the tasks released in that
// frame sum to at most frame * (1 - margin).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exec/status.h"

namespace toponav::exec {

enum class Criticality : unsigned char { kCritical, kNormal, kBackground };
// What happens after a release that ran past its budget.
//  kRunLate:  nothing; later tasks in the frame simply start late.
//  kSkipNext: the task's next release is skipped (counted in `skips`).
//  kDegrade:  the next release runs with StepContext::degrade set.
enum class OverloadPolicy : unsigned char { kRunLate, kSkipNext, kDegrade };

struct TaskSpec {
  std::string name;
  int period_ms = 20;
  int offset_ms = 0;
  int budget_us = 1000;
  Criticality criticality = Criticality::kNormal;
  OverloadPolicy overload = OverloadPolicy::kRunLate;

  bool operator==(const TaskSpec&) const = default;
};

const char* ToString(Criticality c);
const char* ToString(OverloadPolicy p);
std::optional<Criticality> ParseCriticality(std::string_view text);
std::optional<OverloadPolicy> ParseOverloadPolicy(std::string_view text);

// True when `spec` is released in minor frame `frame`.
bool IsReleased(const TaskSpec& spec, int frame_ms, int64_t frame);

// Checks periods and offsets against the frame and the per-frame budget sums. The error names
// the first frame that does not fit and the tasks released in it.
Status CheckSchedulable(const std::vector<TaskSpec>& table, int frame_ms, double margin);

}  // namespace toponav::exec
