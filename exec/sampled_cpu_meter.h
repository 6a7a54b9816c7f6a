// The meter of a run on the robot: a few nanoseconds a release instead of microseconds.
//
// ThreadTimeMeter reads the thread's CPU clock at every release's start and stop; on this KVM
// guest that clock is a system call (0.6-1.3 us), so the meter was 99.6 % of a release's dispatch
// cost. SampledCpuMeter reads only the monotonic clock per release (the vDSO: about 30 ns, no
// system call), and estimates the release's CPU time from it:
//
//   cpu_est(release) = wall(release) * share,   share = min(1, cpu(F) / wall(F))
//
// where F is the last sampled frame: every `sample_every_frames` frames the CPU clock is read at
// the frame's first release and after its last, so cpu(F) / wall(F) is the share of that frame's
// running time the thread really ran. A thread that nothing preempts (SCHED_FIFO on the robot)
// has a share of 1 and each release is charged its wall time: its CPU time plus what the kernel
// took from it (an interrupt, a page fault), never less than it ran. A preempted thread is charged
// its share of the wall time: what it ran on average, not release by release. A release that
// blocks is charged the time it blocked (no fixed-rate task should block). The histograms and
// the budget checks keep their meaning (on the safe side unless the thread is preempted, then
// on average); tests and simulation, which compare
// CPU percentiles with budgets on a shared machine, keep the exact ThreadTimeMeter.
#pragma once

#include <cstdint>

#include "exec/executive.h"

namespace toponav::exec {

class SampledCpuMeter final : public ExecutionMeter {
 public:
  using ReadNs = int64_t (*)();
  static int64_t MonotonicNs();
  static int64_t ThreadCpuNs();
  // `wall` and `cpu` read the clocks (tests script them).
  explicit SampledCpuMeter(int sample_every_frames = 16, ReadNs wall = MonotonicNs,
                           ReadNs cpu = ThreadCpuNs);

  void BeginFrame() override;
  void EndFrame() override;
  void Start(int /*task_index*/) override { wall0_ = wall_(); }
  Sample Stop(int /*task_index*/) override {
    const int64_t wall = wall_() - wall0_;
    return {static_cast<int64_t>(static_cast<double>(wall) * share_), wall};
  }

  double share() const { return share_; }
  int64_t cpu_reads() const { return cpu_reads_; }

 private:
  int sample_every_;
  ReadNs wall_, cpu_;
  int64_t frame_ = 0;
  bool sampling_ = false;
  int64_t frame_wall0_ = 0, frame_cpu0_ = 0;
  int64_t wall0_ = 0;
  double share_ = 1.0;
  int64_t cpu_reads_ = 0;
};

}  // namespace toponav::exec
