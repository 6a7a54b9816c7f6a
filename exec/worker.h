// A worker thread for work that does not fit in one release (design.md, "The executive"): a task
// hands it the job at one release and takes the result at a fixed later release, waiting there
// if the job is not done, so what the task sees never depends on how fast the worker ran and
// replay stays bit-exact. The job runs off the real-time thread and may allocate; Submit and Take
// neither allocate nor throw. The job reads and writes only buffers the task leaves alone between
// Submit and Take.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace toponav::exec {

class Worker {
 public:
  explicit Worker(std::function<void()> job);
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  // Starts the job. Ignored while a job is in flight (Take it first).
  void Submit();
  // Waits until the job submitted last has run; returns at once when none is in flight.
  void Take();
  bool in_flight() const { return in_flight_; }

 private:
  void Loop();

  std::function<void()> job_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool requested_ = false;  // guarded by mutex_
  bool done_ = false;       // guarded by mutex_
  bool stop_ = false;       // guarded by mutex_
  bool in_flight_ = false;  // the task's own view
  std::thread thread_;
};

}  // namespace toponav::exec
