#include "exec/task_stats.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace toponav::exec {
namespace {

double Us(int64_t ns) { return static_cast<double>(ns) / 1000.0; }

}  // namespace

nlohmann::json StatsToJson(const std::vector<TaskSpec>& table,
                           const std::vector<TaskStats>& stats) {
  nlohmann::json tasks = nlohmann::json::array();
  for (size_t i = 0; i < table.size(); ++i) {
    const TaskSpec& t = table[i];
    const TaskStats& s = stats[i];
    tasks.push_back({
        {"name", t.name},
        {"period_ms", t.period_ms},
        {"offset_ms", t.offset_ms},
        {"budget_us", t.budget_us},
        {"criticality", ToString(t.criticality)},
        {"overload", ToString(t.overload)},
        {"releases", s.releases},
        {"overruns", s.overruns},
        {"skips", s.skips},
        {"degraded_runs", s.degraded_runs},
        {"status_counts",
         {{"ok", s.statuses[0]},
          {"no_input", s.statuses[1]},
          {"degraded", s.statuses[2]},
          {"fault", s.statuses[3]}}},
        {"cpu_us_p50", Us(s.cpu_ns.Percentile(0.5))},
        {"cpu_us_p99", Us(s.cpu_ns.Percentile(0.99))},
        {"cpu_us_max", Us(s.cpu_ns.max())},
        {"wall_us_p50", Us(s.wall_ns.Percentile(0.5))},
        {"wall_us_p99", Us(s.wall_ns.Percentile(0.99))},
        {"wall_us_max", Us(s.wall_ns.max())},
    });
  }
  return tasks;
}

std::string FormatTaskTable(const std::vector<TaskSpec>& table) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-16s %9s %9s %10s %-11s %-10s\n", "task", "period_ms",
                "offset_ms", "budget_us", "criticality", "overload");
  out += line;
  for (const TaskSpec& t : table) {
    std::snprintf(line, sizeof(line), "%-16s %9d %9d %10d %-11s %-10s\n", t.name.c_str(),
                  t.period_ms, t.offset_ms, t.budget_us, ToString(t.criticality),
                  ToString(t.overload));
    out += line;
  }
  return out;
}

std::string FormatStatsTable(const std::vector<TaskSpec>& table,
                             const std::vector<TaskStats>& stats, const FrameStats& frames) {
  std::string out;
  char line[320];
  std::snprintf(line, sizeof(line), "%-16s %9s %8s %8s %6s %9s %9s %9s %9s %9s\n", "task",
                "releases", "overruns", "skips", "budget", "cpu_p50", "cpu_p99", "cpu_max",
                "wall_p99", "wall_max");
  out += line;
  for (size_t i = 0; i < table.size(); ++i) {
    const TaskStats& s = stats[i];
    std::snprintf(line, sizeof(line), "%-16s %9lld %8lld %8lld %6d %9.1f %9.1f %9.1f %9.1f %9.1f\n",
                  table[i].name.c_str(), static_cast<long long>(s.releases),
                  static_cast<long long>(s.overruns), static_cast<long long>(s.skips),
                  table[i].budget_us, Us(s.cpu_ns.Percentile(0.5)), Us(s.cpu_ns.Percentile(0.99)),
                  Us(s.cpu_ns.max()), Us(s.wall_ns.Percentile(0.99)), Us(s.wall_ns.max()));
    out += line;
  }
  std::snprintf(line, sizeof(line),
                "frames %lld, missed %lld, lateness p50 %.1f us p99 %.1f us max %.1f us "
                "(times in us, CPU = thread CPU time)\n",
                static_cast<long long>(frames.frames), static_cast<long long>(frames.missed_frames),
                Us(frames.lateness_ns.Percentile(0.5)), Us(frames.lateness_ns.Percentile(0.99)),
                Us(frames.lateness_ns.max()));
  out += line;
  return out;
}

}  // namespace toponav::exec
