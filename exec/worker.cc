#include "exec/worker.h"

#include <utility>

namespace toponav::exec {

Worker::Worker(std::function<void()> job) : job_(std::move(job)), thread_([this] { Loop(); }) {}

Worker::~Worker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Worker::Submit() {
  if (in_flight_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requested_ = true;
    done_ = false;
  }
  in_flight_ = true;
  cv_.notify_all();
}

void Worker::Take() {
  if (!in_flight_) return;
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return done_; });
  in_flight_ = false;
}

void Worker::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return requested_ || stop_; });
    if (stop_) return;
    requested_ = false;
    lock.unlock();
    job_();
    lock.lock();
    done_ = true;
    cv_.notify_all();
  }
}

}  // namespace toponav::exec
