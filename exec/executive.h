// The cyclic executive (design.md, "The executive").
//
// One thread runs minor frames of `frame_ms`. Frame f is released at f * frame; in it the
// environment advances first, then every task whose release falls in the frame runs to
// completion in table order, then every channel is hashed and the observers (recorder, replay
// verifier, telemetry) see the frame. Release times are computed, never accumulated, so a late
// frame does not shift later ones.
//
// Overload handling reacts to measured CPU time only on a real clock (or when a test asks for it
// with a scripted meter): on the virtual clock measured times are recorded but never change
// what runs, so simulation and replay are bit-exact on any machine. What the policies did on the
// real clock (skipped or degraded releases, frames skipped to catch up) goes to the observers as
// the frame's schedule; replay takes it from the log (Environment::RecordedSchedule), so a run
// that overran on the robot replays bit for bit. Frames skipped to catch up are still observed,
// with every task skipped, so a log's frames stay contiguous.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "exec/channel.h"
#include "exec/clock.h"
#include "exec/rng.h"
#include "exec/status.h"
#include "exec/task.h"
#include "exec/task_stats.h"
#include "exec/task_table.h"

namespace toponav::exec {

struct ExecutiveOptions {
  int frame_ms = 20;
  double budget_margin = 0.2;     // fraction of each frame kept free of budgets
  uint64_t seed = 1;              // run seed; each task's generator derives from it
  bool enforce_overload = false;  // apply overload policies in virtual time (tests)
  int max_catchup_frames = 5;     // further behind than this, skip ahead and count missed
};

// Measures one release. ThreadTimeMeter reads thread CPU time and CLOCK_MONOTONIC at each;
// SampledCpuMeter (sampled_cpu_meter.h, the robot's) the monotonic clock alone; tests script
// durations to exercise the overload policies deterministically.
class ExecutionMeter {
 public:
  struct Sample {
    int64_t cpu_ns = 0;
    int64_t wall_ns = 0;
  };
  virtual ~ExecutionMeter() = default;
  // Around each frame's releases (after the wait for the frame, before its observers).
  virtual void BeginFrame() {}
  virtual void EndFrame() {}
  virtual void Start(int task_index) = 0;
  virtual Sample Stop(int task_index) = 0;
};

class ThreadTimeMeter final : public ExecutionMeter {
 public:
  void Start(int task_index) override;
  Sample Stop(int task_index) override;

 private:
  Duration cpu0_{0};
  Duration wall0_{0};
};

// Sees every completed frame: the recorder writes it, the replay verifier compares it.
class FrameObserver {
 public:
  virtual ~FrameObserver() = default;
  // `hashes` has one entry per channel, in ChannelBus::channels() order.
  virtual void OnFrameEnd(int64_t frame, Duration now, const std::vector<uint64_t>& hashes) = 0;
  // Called before OnFrameEnd in a frame where some released task was skipped or degraded: one
  // TaskAction per table row. The recorder writes it so that replay does the same.
  virtual void OnIrregularSchedule(int64_t /*frame*/, Duration /*now*/,
                                   const std::vector<uint8_t>& /*actions*/) {}
};

class Executive {
 public:
  Executive(ExecutiveOptions options, Clock* clock, ExecutionMeter* meter);

  // Adds a task; the table order is the order of calls. The executive does not own tasks.
  void AddTask(const TaskSpec& spec, Task* task);
  void SetEnvironment(Environment* environment) { environment_ = environment; }
  void AddObserver(FrameObserver* observer) { observers_.push_back(observer); }

  // Wires every task, checks the wiring and the schedule. Refuses to start on any error.
  Status Start();
  // Runs one frame (sleeping until its release on a real clock).
  void RunFrame();
  // Runs frames until `frames` have run or *stop becomes true.
  void Run(int64_t frames, const std::atomic<bool>* stop = nullptr);

  const std::vector<TaskSpec>& table() const { return table_; }
  const std::vector<TaskStats>& task_stats() const { return stats_; }
  const FrameStats& frame_stats() const { return frame_stats_; }
  const ChannelBus& bus() const { return bus_; }
  ChannelBus& bus() { return bus_; }
  int64_t next_frame() const { return frame_; }
  // FNV-1a over every frame's channel hashes so far.
  uint64_t run_hash() const { return run_hash_.digest(); }

 private:
  // Runs or skips row i in the current frame; `recorded` is the action replay imposes, if any.
  TaskAction RunTask(size_t i, bool frame_late, const TaskAction* recorded);
  // Hashes the channels, tells the observers (the schedule first when irregular), next frame.
  void EndFrame(Duration release, bool irregular);
  void SkipAhead(int64_t to_frame);

  ExecutiveOptions options_;
  Clock* clock_;
  ExecutionMeter* meter_;
  Environment* environment_ = nullptr;
  std::vector<FrameObserver*> observers_;
  std::vector<TaskSpec> table_;
  std::vector<Task*> tasks_;
  std::vector<Rng> rngs_;
  std::vector<TaskStats> stats_;
  std::vector<unsigned char> skip_next_;
  std::vector<unsigned char> degrade_next_;
  std::vector<uint8_t> actions_;  // this frame's TaskAction per row
  FrameStats frame_stats_;
  ChannelBus bus_;
  std::vector<uint64_t> hashes_;
  Hasher run_hash_;
  int64_t frame_ = 0;
};

}  // namespace toponav::exec
