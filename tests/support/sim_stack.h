// The robot stack on the simulated base, wired as `toponav sim` does, for task-level tests.
#pragma once

#include <memory>

#include "exec/app/config.h"
#include "exec/app/robot_stack.h"
#include "exec/byte_stream.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "hal/sim/sim_kobuki.h"

namespace toponav::testing {

// Passes bytes through until closed (an unplugged cable).
class GatedStream final : public exec::ByteStream {
 public:
  explicit GatedStream(exec::ByteStream* inner) : inner_(inner) {}
  size_t Read(std::span<uint8_t> out) override { return open ? inner_->Read(out) : 0; }
  bool Write(std::span<const uint8_t> bytes) override { return open && inner_->Write(bytes); }
  bool open = true;

 private:
  exec::ByteStream* inner_;
};

struct SimStack {
  explicit SimStack(const app::Config& config = {})
      : sim(hal::sim::SimKobukiParams{}, 7, {}),
        gate(sim.driver_port()),
        executive(app::ExecutiveOptionsFrom(config), &clock, &meter) {
    executive.SetEnvironment(&sim);
    build_status = stack.Build(config, &gate, &executive);
    if (build_status.ok()) build_status = executive.Start();
  }
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  hal::sim::SimKobuki sim;
  GatedStream gate;
  exec::Executive executive;
  app::RobotStack stack;
  exec::Status build_status = exec::Status::Ok();
};

}  // namespace toponav::testing
