#include "exec/app/session/emulate.h"

#include <spdlog/spdlog.h>
#include <filesystem>
#include <iostream>

#include "exec/app/session/output_folder.h"
#include "exec/clock.h"
#include "hal/sim/pty_link.h"
#include "hal/sim/scenario_loader.h"
#include "hal/sim/sim_environment.h"

namespace toponav::app {

int RunEmulator(const EmulateArgs& args) {
  hal::sim::Scenario scenario;
  hal::sim::World world;
  if (!args.scenario_path.empty()) {
    if (exec::Status s = hal::sim::LoadScenario(args.scenario_path, &scenario); !s.ok()) {
      spdlog::error("{}", s.message());
      return 2;
    }
    if (exec::Status s = hal::sim::LoadWorld(scenario.world_path, scenario.resolution_m, &world);
        !s.ok()) {
      spdlog::error("{}: key 'world': {}", scenario.source, s.message());
      return 2;
    }
  } else {
    world = hal::sim::EmptyRoom();
  }
  // One emulator per folder: a second would replace the first one's device links.
  std::unique_ptr<OutputFolder> claim;
  if (exec::Status s = OutputFolder::Claim(args.dir, {false, args.command, {}}, &claim); !s.ok()) {
    spdlog::error("{}", s.message());
    return 2;
  }
  hal::sim::SimEnvironmentParams params;
  params.base.frame_s = args.config.executive.frame_ms * 1e-3;
  hal::sim::SimEnvironment sim(params, world.grid, scenario, args.config.executive.seed);
  hal::sim::PtyLink base(sim.base_port(), args.dir + "/kobuki");
  hal::sim::PtyLink front(sim.front_laser_port(), args.dir + "/laser_front");
  hal::sim::PtyLink rear(sim.rear_laser_port(), args.dir + "/laser_rear");
  std::string error;
  for (hal::sim::PtyLink* link : {&base, &front, &rear}) {
    if (!link->Plug(&error)) {
      spdlog::error("{}", error);
      return 2;
    }
  }
  std::cout << "emulating the robot: " << base.link_path() << ", " << front.link_path() << ", "
            << rear.link_path() << "\n"
            << "for `toponav run`, put these lines in its config (camera: no emulated camera):\n"
            << "devices:\n  base: {port: " << base.link_path()
            << "}\n  laser_front: {port: " << front.link_path()
            << "}\n  laser_rear: {port: " << rear.link_path() << "}\n  camera: {enabled: false}"
            << std::endl;
  exec::MonotonicClock clock;
  const int frame_ms = args.config.executive.frame_ms;
  const auto frames = static_cast<int64_t>(args.duration_s * 1000.0 / frame_ms);
  for (int64_t f = 0; f < frames && (args.stop == nullptr || !args.stop->load()); ++f) {
    clock.SleepUntil(exec::Milliseconds(f * frame_ms));
    for (hal::sim::PtyLink* link : {&base, &front, &rear}) link->Pump();
    sim.Advance(f, exec::Milliseconds(f * frame_ms));
    for (hal::sim::PtyLink* link : {&base, &front, &rear}) link->Pump();
  }
  std::cout << "emulator done: truth x " << sim.pose().x_m << " m, y " << sim.pose().y_m
            << " m, collisions " << sim.collisions() << ", last command v "
            << sim.base().commanded_v_mps() << " m/s, w " << sim.base().commanded_omega_radps()
            << " rad/s" << std::endl;
  return 0;
}

}  // namespace toponav::app
