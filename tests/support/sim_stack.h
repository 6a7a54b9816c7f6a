// The robot stack on the simulated robot in an empty 12 m x 12 m room, wired as `toponav sim`
// does, with a gate on every device stream to pull the plug in tests.
#pragma once

#include <memory>
#include <vector>

#include "exec/app/config/config.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/byte_stream.h"
#include "exec/clock.h"
#include "exec/executive.h"
#include "hal/sim/sim_environment.h"
#include "hal/sim/world_loader.h"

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

inline algorithms::OccupancyGrid EmptyRoom() { return hal::sim::EmptyRoom().grid; }

// The default config with the scripted drive asked for explicitly (without goals it drives the
// rounded square; with the defaults alone the robot holds still).
inline app::Config ScriptedDrive(app::Config config = {}) {
  config.nav.controller = app::NavControllerKind::kScripted;
  return config;
}

struct SimStack {
  // `goals` (odom frame) make the drive row run config.nav.controller.
  explicit SimStack(const app::Config& config = {}, const hal::sim::Scenario& scenario = {},
                    algorithms::OccupancyGrid world = EmptyRoom(),
                    const std::vector<algorithms::Pose2d>& goals = {},
                    const algorithms::ReferenceMap* map = nullptr,
                    const algorithms::Pose2d* route_to = nullptr, bool explore = false,
                    bool global_start = false, const hal::sim::SimEnvironmentParams& env = {})
      : sim(env, std::move(world), scenario, 7),
        base_gate(sim.base_port()),
        front_gate(sim.front_laser_port()),
        rear_gate(sim.rear_laser_port()),
        executive(app::ExecutiveOptionsFrom(config), &clock, &meter) {
    executive.SetEnvironment(&sim);
    if (map != nullptr) stack.SetLocalization(map, scenario.start);
    if (route_to != nullptr) stack.SetRoute(*route_to);
    stack.SetExplore(explore);
    stack.SetGlobalStart(global_start);
    build_status = stack.Build(config, {&base_gate, &front_gate, &rear_gate, sim.camera_port()},
                               goals, &executive);
    if (build_status.ok()) build_status = executive.Start();
  }
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  hal::sim::SimEnvironment sim;
  GatedStream base_gate;
  GatedStream front_gate;
  GatedStream rear_gate;
  exec::Executive executive;
  app::RobotStack stack;
  exec::Status build_status = exec::Status::Ok();
};

}  // namespace toponav::testing
