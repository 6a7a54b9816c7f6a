#include "exec/clock.h"

#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <time.h>

#include <cerrno>
#include <cstring>

namespace toponav::exec {
namespace {

Duration Read(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return Duration(static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec);
}

}  // namespace

Duration MonotonicNow() { return Read(CLOCK_MONOTONIC); }
Duration ThreadCpuNow() { return Read(CLOCK_THREAD_CPUTIME_ID); }

MonotonicClock::MonotonicClock() : origin_(MonotonicNow()) {}

void MonotonicClock::Restart() { origin_ = MonotonicNow(); }

Duration MonotonicClock::Now() const { return MonotonicNow() - origin_; }

void MonotonicClock::SleepUntil(Duration deadline) {
  const int64_t abs_ns = (origin_ + deadline).count();
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(abs_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(abs_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

void MinimiseTimerSlack() { prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL); }

std::string RequestRealtime(int priority, bool lock_memory) {
  MinimiseTimerSlack();
  std::string refused;
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    refused += std::string("SCHED_FIFO priority ") + std::to_string(priority) + " refused (" +
               std::strerror(errno) + ")";
  }
  if (lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    refused += std::string(refused.empty() ? "" : "; ") + "mlockall refused (" +
               std::strerror(errno) + ")";
  }
  return refused;
}

}  // namespace toponav::exec
