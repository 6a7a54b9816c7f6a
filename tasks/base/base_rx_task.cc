#include "tasks/base/base_rx_task.h"

#include <optional>

namespace toponav::tasks {

exec::Status BaseRxTask::Wire(exec::ChannelBus& bus) {
  state_out_ = bus.Provide<BaseStateMsg>(kChannelBaseState);
  odom_out_ = bus.Provide<OdometryMsg>(kChannelOdom);
  return exec::Status::Ok();
}

exec::StepStatus BaseRxTask::Step(const exec::StepContext& ctx) {
  if (!base_->Poll(&feedback_)) return exec::StepStatus::kNoInput;
  // dt from the base's own millisecond counter (wraps at 2^16), not from host receipt time.
  const int dt_ms =
      have_time_ ? algorithms::WheelOdometry::TickDelta(feedback_.device_time_ms, last_device_ms_)
                 : 0;
  have_time_ = true;
  last_device_ms_ = feedback_.device_time_ms;
  const std::optional<double> gyro =
      feedback_.has_inertial ? std::optional<double>(feedback_.gyro_angle_rad) : std::nullopt;
  const algorithms::OdometryEstimate& est = odometry_.Update(
      feedback_.left_encoder, feedback_.right_encoder, gyro, dt_ms > 0 ? dt_ms * 1e-3 : 0.0);

  const hal::BaseHealth health = base_->health();
  BaseStateMsg state;
  state.bumper = feedback_.bumper;
  state.wheel_drop = feedback_.wheel_drop;
  state.cliff = feedback_.cliff;
  state.buttons = feedback_.buttons;
  state.charger = feedback_.charger;
  state.battery_v = feedback_.battery_v;
  state.frames_ok = health.frames_ok;
  state.checksum_errors = health.checksum_errors;
  state.connected = health.connected;
  state_out_.Publish(state, ctx.now);

  OdometryMsg odom;
  odom.x_m = est.pose.x_m;
  odom.y_m = est.pose.y_m;
  odom.yaw_rad = est.pose.yaw_rad;
  odom.v_mps = est.v_mps;
  odom.omega_radps = est.omega_radps;
  odom_out_.Publish(odom, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
