// `toponav emulate`: the simulated robot (Kobuki, two URG-04LX) behind pseudo-terminals, in real
// time, for hardware-in-the-loop runs of `toponav run` without the robot: the devices appear as
// DIR/kobuki, DIR/laser_front and DIR/laser_rear (point devices.*.port at them).
#pragma once

#include <atomic>
#include <string>

#include "exec/app/config/config.h"

namespace toponav::app {

struct EmulateArgs {
  Config config;
  std::string scenario_path;  // empty: the empty 12 m room
  std::string dir = "emulated";
  double duration_s = 60.0;
  const std::atomic<bool>* stop = nullptr;  // set by SIGINT / SIGTERM / SIGHUP: ends the run
  const std::atomic<int>* stop_signal = nullptr;
  std::string command;  // the command line, shown to a second emulator refused on `dir`
};

int RunEmulator(const EmulateArgs& args);

}  // namespace toponav::app
