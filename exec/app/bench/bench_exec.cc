#include "exec/app/bench/bench_exec.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <thread>
#include <vector>

#include "exec/app/report/sample_stats.h"
#include "exec/app/session/session.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "exec/sampled_cpu_meter.h"

namespace toponav::app::bench {
namespace {

class NopTask final : public exec::Task {
 public:
  exec::Status Wire(exec::ChannelBus& /*bus*/) override { return exec::Status::Ok(); }
  exec::StepStatus Step(const exec::StepContext& /*ctx*/) override { return exec::StepStatus::kOk; }
};

// Measures nothing: isolates the scheduler's own cost from the clock reads of the real meter.
class NullMeter final : public exec::ExecutionMeter {
 public:
  void Start(int /*task*/) override {}
  Sample Stop(int /*task*/) override { return {}; }
};

// Wall time of `frames` frames of `tasks` no-op tasks on the virtual clock, in ns.
double DispatchWallNs(int tasks, int frames, exec::ExecutionMeter* meter) {
  exec::VirtualClock clock;
  exec::ExecutiveOptions options;
  exec::Executive executive(options, &clock, meter);
  std::vector<NopTask> nops(static_cast<size_t>(tasks));
  for (int i = 0; i < tasks; ++i) {
    executive.AddTask({"nop" + std::to_string(i), 20, 0, 10, exec::Criticality::kNormal,
                       exec::OverloadPolicy::kRunLate},
                      &nops[static_cast<size_t>(i)]);
  }
  if (!executive.Start().ok()) return 0.0;
  const exec::Duration t0 = exec::MonotonicNow();
  executive.Run(frames);
  return static_cast<double>((exec::MonotonicNow() - t0).count());
}

void BusyFor(double ms) {
  const exec::Duration until =
      exec::MonotonicNow() + exec::Duration(static_cast<int64_t>(ms * 1e6));
  while (exec::MonotonicNow() < until) {
  }
}

nlohmann::json Percentiles(const std::vector<double>& v) {
  return {{"p50", Quantile(v, 0.5)}, {"p99", Quantile(v, 0.99)}, {"max", Quantile(v, 1.0)}};
}

// Lateness of wake-up k against the ideal release k * period, in microseconds.
std::vector<double> LatenessAbsolute(int n, double work_ms) {
  exec::MonotonicClock clock;
  std::vector<double> late;
  for (int k = 1; k <= n; ++k) {
    const exec::Duration release = exec::Milliseconds(20) * k;
    clock.SleepUntil(release);
    late.push_back(exec::ToMicroseconds(clock.Now() - release));
    BusyFor(work_ms);
  }
  return late;
}

std::vector<double> LatenessRelative(int n, double work_ms) {
  exec::MonotonicClock clock;
  std::vector<double> late;
  for (int k = 1; k <= n; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the naive loop
    const exec::Duration release = exec::Milliseconds(20) * k;
    late.push_back(exec::ToMicroseconds(clock.Now() - release));
    BusyFor(work_ms);
  }
  return late;
}

// Peak RSS of a child process running a long simulation (so this process's own heap does not
// count), in MB.
double LongRunPeakRssMb(double sim_s, const std::string& out_dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    SimArgs args;
    args.out_dir = out_dir;
    args.duration_s = sim_s;
    args.quiet = true;
    const SessionResult r = RunSim(args);
    _exit(r.exit_code);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) < 0) return -1.0;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

nlohmann::json BenchExec(const BenchExecArgs& args) {
  nlohmann::json out;
  out["bench"] = "exec";
  out["inputs"] = {
      {"dispatch_frames", args.dispatch_frames}, {"dispatch_tasks", args.dispatch_tasks},
      {"wakeups_per_method", args.wakeups},      {"period_ms", 20},
      {"work_ms_per_cycle", args.work_ms},       {"replay_sim_s", args.replay_s},
      {"long_run_sim_s", args.long_run_s}};

  // Dispatch: the extra wall time per task release, from runs with and without the tasks, with
  // the robot's meter (SampledCpuMeter: the monotonic clock per release, the CPU clock every 16th
  // frame), the exact one of simulation and the tests (ThreadTimeMeter: both clocks per release)
  // and without any meter.
  exec::SampledCpuMeter robot_meter;
  exec::ThreadTimeMeter thread_meter;
  NullMeter null_meter;
  for (auto [key, meter] :
       {std::pair{"dispatch_ns_per_task", static_cast<exec::ExecutionMeter*>(&robot_meter)},
        std::pair{"dispatch_ns_per_task_thread_cpu_meter",
                  static_cast<exec::ExecutionMeter*>(&thread_meter)},
        std::pair{"dispatch_ns_per_task_no_meter",
                  static_cast<exec::ExecutionMeter*>(&null_meter)}}) {
    std::vector<double> per_task;
    for (int rep = 0; rep < 5; ++rep) {
      const double with = DispatchWallNs(args.dispatch_tasks, args.dispatch_frames, meter);
      const double without = DispatchWallNs(0, args.dispatch_frames, meter);
      per_task.push_back((with - without) /
                         (static_cast<double>(args.dispatch_frames) * args.dispatch_tasks));
    }
    std::sort(per_task.begin(), per_task.end());
    out[std::string(key) + "_median"] = per_task[per_task.size() / 2];
  }

  exec::MinimiseTimerSlack();  // as `toponav run` does; applies to both sleep methods
  out["wakeup_lateness_us"] = {
      {"absolute_deadline", Percentiles(LatenessAbsolute(args.wakeups, args.work_ms))},
      {"naive_relative_sleep", Percentiles(LatenessRelative(args.wakeups, args.work_ms))}};

  const std::string dir =
      std::filesystem::temp_directory_path() / ("toponav_bench_exec_" + std::to_string(getpid()));
  SimArgs sim;
  sim.out_dir = dir;
  sim.duration_s = args.replay_s;
  sim.record = true;
  sim.quiet = true;
  const SessionResult recorded = RunSim(sim);
  ReplayArgs replay;
  replay.log_path = dir + "/run.bag";
  replay.verify = true;
  replay.quiet = true;
  const SessionResult replayed = RunReplay(replay);
  out["sim_record_speed_x_realtime"] = args.replay_s / std::max(recorded.wall_s, 1e-9);
  out["replay_verify_speed_x_realtime"] = args.replay_s / std::max(replayed.wall_s, 1e-9);
  out["replay_verified"] = replayed.exit_code == 0 && replayed.run_hash == recorded.run_hash;

  // Peak RSS of the long run against a 10 s run (the shared libraries dominate both): the
  // difference is what a long run accumulates.
  const double short_mb = LongRunPeakRssMb(10.0, dir + "/short");
  const double long_mb = LongRunPeakRssMb(args.long_run_s, dir + "/long");
  out["long_run_peak_rss_mb"] = long_mb;
  out["short_run_peak_rss_mb"] = short_mb;
  out["long_run_rss_growth_mb"] = long_mb - short_mb;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return out;
}

}  // namespace toponav::app::bench
