// Injected clocks (design.md): a virtual clock for simulation and replay, where frames run back to
// back as fast as the CPU allows, and a monotonic clock with absolute-deadline sleeps for the
// robot. Only the executive holds a clock; tasks get the frame time.
#pragma once

#include <string>

#include "exec/time.h"

namespace toponav::exec {

class Clock {
 public:
  virtual ~Clock() = default;
  // Time since the clock's start.
  virtual Duration Now() const = 0;
  // Blocks until Now() >= deadline (returns at once if it already is).
  virtual void SleepUntil(Duration deadline) = 0;
  // True for the virtual clock: overload policies then never react to measured CPU time, which
  // keeps simulation and replay bit-exact on any machine.
  virtual bool is_virtual() const = 0;
};

class VirtualClock final : public Clock {
 public:
  Duration Now() const override { return now_; }
  void SleepUntil(Duration deadline) override {
    if (deadline > now_) now_ = deadline;
  }
  bool is_virtual() const override { return true; }

 private:
  Duration now_{0};
};

// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME): a late wake-up never shifts later ones.
class MonotonicClock final : public Clock {
 public:
  MonotonicClock();
  // Makes now the clock's zero (call right before the first frame, after start-up work).
  void Restart();
  Duration Now() const override;
  void SleepUntil(Duration deadline) override;
  bool is_virtual() const override { return false; }

 private:
  Duration origin_{0};
};

// Raw CLOCK_MONOTONIC and CLOCK_THREAD_CPUTIME_ID readings for the executive's statistics.
Duration MonotonicNow();
Duration ThreadCpuNow();

// Sets this thread's timer slack to 1 ns (the default 50 us delays every absolute-deadline
// wake-up by up to that much).
void MinimiseTimerSlack();

// Also minimises the timer slack. Asks for SCHED_FIFO at `priority` and mlockall. Returns an empty
// string when both were granted, otherwise one sentence saying what was refused (the caller warns
// once).
std::string RequestRealtime(int priority, bool lock_memory);

}  // namespace toponav::exec
