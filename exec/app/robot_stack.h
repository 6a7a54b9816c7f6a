// The composition of the robot stack: the Kobuki driver over a base byte stream and the task
// table. The same stack runs on the robot, in simulation and in replay; only the stream and the
// environment differ (exec/app/session.cc picks them).
#pragma once

#include <memory>
#include <vector>

#include "exec/app/config.h"
#include "exec/byte_stream.h"
#include "exec/executive.h"
#include "hal/kobuki/kobuki_base.h"

namespace toponav::app {

// The built-in task table, in execution order within a frame: sense, decide, guard, act.
std::vector<exec::TaskSpec> DefaultTaskTable();

class RobotStack {
 public:
  // Builds the driver and the tasks and adds them to `executive` in table order (with the
  // config's overrides). Fails on an unknown task name in the config.
  exec::Status Build(const Config& config, exec::ByteStream* base_port, exec::Executive* executive);
  hal::kobuki::KobukiBase* base() { return base_.get(); }

 private:
  std::unique_ptr<hal::kobuki::KobukiBase> base_;
  std::vector<std::unique_ptr<exec::Task>> tasks_;
};

exec::ExecutiveOptions ExecutiveOptionsFrom(const Config& config);

}  // namespace toponav::app
