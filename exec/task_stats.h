// Per-task and per-frame statistics of the executive: releases, overruns (CPU time past budget),
// skips, step statuses, and histograms of thread CPU time and wall time per release.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "exec/histogram.h"
#include "exec/status.h"
#include "exec/task_table.h"

namespace toponav::exec {

struct TaskStats {
  int64_t releases = 0;  // scheduled releases, whether run or skipped
  int64_t overruns = 0;  // runs whose CPU time exceeded the budget
  int64_t skips = 0;     // releases not run (skip_next policy, shed in a late frame, catch-up)
  int64_t degraded_runs = 0;
  std::array<int64_t, 4> statuses{};  // indexed by StepStatus
  Histogram cpu_ns;
  Histogram wall_ns;
};

struct FrameStats {
  int64_t frames = 0;
  int64_t missed_frames = 0;  // frames that started after their own deadline, or were skipped
  Histogram lateness_ns;      // start of frame minus its release time (0 in virtual time)
};

// One row per task, as printed at exit and written to summary.json.
nlohmann::json StatsToJson(const std::vector<TaskSpec>& table, const std::vector<TaskStats>& stats);
std::string FormatStatsTable(const std::vector<TaskSpec>& table,
                             const std::vector<TaskStats>& stats, const FrameStats& frames);
// The task table itself (name, period, offset, budget, criticality, overload policy).
std::string FormatTaskTable(const std::vector<TaskSpec>& table);

}  // namespace toponav::exec
