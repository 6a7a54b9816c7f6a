// One task on a ChannelBus of its own, for the tasks' unit tests: the test plays every other task
// (it writes the task's inputs and reads its outputs) and the device behind it (fakes of the HAL
// interfaces), and steps the task at frame times it chooses.
#pragma once

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "exec/channel.h"
#include "exec/rng.h"
#include "exec/task.h"
#include "hal/base.h"
#include "hal/camera.h"
#include "hal/laser.h"

namespace toponav::testing {

class TaskHarness {
 public:
  // Wires `task` (which must outlive the harness) under `name`; a task that fails to wire fails
  // the test here (a test of a wiring error passes `expect_wired` false and reads wire_status).
  explicit TaskHarness(exec::Task* task, const std::string& name = "task", bool expect_wired = true)
      : task_(task), rng_(1) {
    bus_.BeginTask(name);
    wire_status = task_->Wire(bus_);
    bus_.BeginTask("test");
    if (expect_wired) {
      EXPECT_TRUE(wire_status.ok()) << name << ": " << wire_status.message();
    }
  }
  // The test's handle to publish one of the task's inputs.
  template <exec::Hashable T>
  exec::Writer<T> Input(const std::string& channel) {
    return bus_.Provide<T>(channel);
  }
  // The test's handle to read one of the task's outputs.
  template <exec::Hashable T>
  exec::Reader<T> Output(const std::string& channel) const {
    return bus_.Peek<T>(channel);
  }
  // One release at frame `frame` of `frame_ms`.
  exec::StepStatus Step(int64_t frame, int frame_ms = 20) {
    exec::StepContext ctx;
    ctx.frame = frame;
    ctx.now = exec::Milliseconds(frame * frame_ms);
    ctx.rng = &rng_;
    return task_->Step(ctx);
  }
  static exec::Duration At(int64_t frame, int frame_ms = 20) {
    return exec::Milliseconds(frame * frame_ms);
  }
  const exec::ChannelBus& bus() const { return bus_; }

  exec::Status wire_status = exec::Status::Ok();

 private:
  exec::Task* task_;
  exec::ChannelBus bus_;
  exec::Rng rng_;
};

// A base that returns queued feedback frames and records the commands it was sent.
class FakeBase final : public hal::Base {
 public:
  std::deque<hal::BaseFeedback> feedback;       // one per Poll, oldest first
  std::vector<std::pair<double, double>> sent;  // (v, omega) per SendVelocity
  hal::BaseHealth health_value;

  bool Poll(hal::BaseFeedback* latest) override {
    if (feedback.empty()) return false;
    *latest = feedback.front();
    feedback.pop_front();
    return true;
  }
  bool SendVelocity(double v_mps, double omega_radps) override {
    sent.emplace_back(v_mps, omega_radps);
    return true;
  }
  bool SetLeds(uint8_t) override { return true; }
  bool PlaySound(uint8_t) override { return true; }
  hal::BaseHealth health() const override { return health_value; }
};

// A device that returns queued items, one per Poll, oldest first.
template <typename Interface, typename Item, typename Health>
class QueuedDevice final : public Interface {
 public:
  std::deque<Item> items;
  bool Poll(Item* latest) override {
    if (items.empty()) return false;
    *latest = items.front();
    items.pop_front();
    return true;
  }
  Health health() const override { return {}; }
};
using FakeLaser = QueuedDevice<hal::Laser, hal::LaserScan, hal::LaserHealth>;
using FakeCamera = QueuedDevice<hal::Camera, hal::Panorama, hal::CameraHealth>;

}  // namespace toponav::testing
