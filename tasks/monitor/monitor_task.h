// monitor: a slow health summary (battery, link statistics, distance driven).
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    base_state (BaseStateMsg), odom (OdometryMsg)
//   outputs   health (HealthMsg)
//   missing   no base_state: publishes nothing and returns kNoInput
//
// Battery percent as kobuki_core: 95 (V - 13.2) / (16.5 - 13.2) + 5, clamped to [0, 100];
// low below 14.0 V.
#pragma once

#include "exec/task.h"
#include "tasks/messages.h"

namespace toponav::tasks {

double BatteryPercent(double battery_v);

class MonitorTask final : public exec::Task {
 public:
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  exec::Reader<BaseStateMsg> base_in_;
  exec::Reader<OdometryMsg> odom_in_;
  exec::Writer<HealthMsg> health_out_;
  double distance_m_ = 0.0;
  double last_x_m_ = 0.0;
  double last_y_m_ = 0.0;
  bool have_last_ = false;
};

}  // namespace toponav::tasks
