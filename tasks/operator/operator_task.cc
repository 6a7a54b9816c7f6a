#include "tasks/operator/operator_task.h"

#include <cmath>

namespace toponav::tasks {

exec::Status OperatorTask::Wire(exec::ChannelBus& bus) {
  if (port_ == nullptr) return exec::Status::Error("operator: no operator stream");
  out_ = bus.Provide<OperatorMsg>(kChannelOperator);
  return exec::Status::Ok();
}

bool OperatorTask::Valid(const OperatorCommand& c) const {
  const double values[6] = {c.x_m, c.y_m, c.yaw_rad, c.var_x, c.var_y, c.var_yaw};
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  if (std::hypot(c.x_m, c.y_m) > kMaxRange_m || std::fabs(c.yaw_rad) > 100.0) return false;
  if (c.kind == OperatorKind::kVelocity &&
      (std::fabs(c.x_m) > kMaxSpeed_mps || std::fabs(c.yaw_rad) > kMaxTurn_radps)) {
    return false;
  }
  if (c.kind == OperatorKind::kInitialPose) {
    for (double v : {c.var_x, c.var_y, c.var_yaw}) {
      if (v < 0.0 || v > kMaxVariance) return false;
    }
  }
  return true;
}

exec::StepStatus OperatorTask::Step(const exec::StepContext& ctx) {
  bool refused = false;
  for (int r = 0; r < kMaxReads; ++r) {
    const size_t n = port_->Read(buffer_);
    if (n == 0) break;
    decoder_.Push(std::span<const uint8_t>(buffer_.data(), n));
    OperatorCommand c;
    while (decoder_.Next(&c)) {
      if (Valid(c)) {
        Accept(c, ctx.now);
      } else {
        ++msg_.refused;
        refused = true;
      }
    }
  }
  refused = refused || decoder_.bad_frames() != msg_.bad_frames;
  msg_.bad_frames = decoder_.bad_frames();
  // Published every step so that readers see it from the first frame; a new goal or pose is a
  // new count.
  out_.Publish(msg_, ctx.now);
  return refused ? exec::StepStatus::kDegraded : exec::StepStatus::kOk;
}

void OperatorTask::Accept(const OperatorCommand& c, exec::Duration now) {
  if (c.kind == OperatorKind::kVelocity) {
    ++msg_.velocities;
    msg_.cmd_v_mps = c.x_m;
    msg_.cmd_omega_radps = c.yaw_rad;
    msg_.velocity_at_ns = now.count();
    return;
  }
  const double yaw = std::remainder(c.yaw_rad, 2.0 * M_PI);
  if (c.kind == OperatorKind::kGoal) {
    ++msg_.goals;
    msg_.goal_x_m = c.x_m;
    msg_.goal_y_m = c.y_m;
    msg_.goal_yaw_rad = yaw;
  } else {
    ++msg_.poses;
    msg_.pose_x_m = c.x_m;
    msg_.pose_y_m = c.y_m;
    msg_.pose_yaw_rad = yaw;
    msg_.pose_var_x = c.var_x;
    msg_.pose_var_y = c.var_y;
    msg_.pose_var_yaw = c.var_yaw;
  }
}

}  // namespace toponav::tasks
