#include "tasks/monitor/monitor_task.h"

#include <algorithm>
#include <cmath>

namespace toponav::tasks {

double BatteryPercent(double battery_v) {
  constexpr double kCapacityV = 16.5;
  constexpr double kDangerousV = 13.2;
  return std::clamp(95.0 * (battery_v - kDangerousV) / (kCapacityV - kDangerousV) + 5.0, 0.0,
                    100.0);
}

exec::Status MonitorTask::Wire(exec::ChannelBus& bus) {
  base_in_ = bus.Subscribe<BaseStateMsg>(kChannelBaseState);
  odom_in_ = bus.Subscribe<OdometryMsg>(kChannelOdom);
  health_out_ = bus.Provide<HealthMsg>(kChannelHealth);
  return exec::Status::Ok();
}

exec::StepStatus MonitorTask::Step(const exec::StepContext& ctx) {
  if (!base_in_.has_value()) return exec::StepStatus::kNoInput;
  if (odom_in_.has_value()) {
    const OdometryMsg& o = odom_in_.value();
    if (have_last_) distance_m_ += std::hypot(o.x_m - last_x_m_, o.y_m - last_y_m_);
    last_x_m_ = o.x_m;
    last_y_m_ = o.y_m;
    have_last_ = true;
  }
  const BaseStateMsg& b = base_in_.value();
  HealthMsg h;
  h.battery_percent = BatteryPercent(b.battery_v);
  h.low_battery = b.battery_v < 14.0;
  h.base_frames_ok = b.frames_ok;
  h.base_checksum_errors = b.checksum_errors;
  h.distance_m = distance_m_;
  health_out_.Publish(h, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
