#include "tasks/safety/safety_task.h"

namespace toponav::tasks {

exec::Status SafetyTask::Wire(exec::ChannelBus& bus) {
  cmd_in_ = bus.Subscribe<VelocityMsg>(kChannelCmdVel);
  base_in_ = bus.Subscribe<BaseStateMsg>(kChannelBaseState);
  if (limits_.require_laser) scan_in_ = bus.Subscribe<ScanMsg>(kChannelScan);
  safe_out_ = bus.Provide<VelocityMsg>(kChannelSafeCmd);
  return exec::Status::Ok();
}

exec::StepStatus SafetyTask::Step(const exec::StepContext& ctx) {
  algorithms::GovernorInput in;
  if (cmd_in_.has_value()) {
    in.cmd_v_mps = cmd_in_.value().v_mps;
    in.cmd_omega_radps = cmd_in_.value().omega_radps;
    in.cmd_age_s = exec::ToSeconds(ctx.now - cmd_in_.stamp());
  }
  if (base_in_.has_value()) {
    in.base_age_s = exec::ToSeconds(ctx.now - base_in_.stamp());
    in.hazard = base_in_.value().hazard();
  }
  if (scan_in_.has_value()) {
    const ScanMsg& scan = scan_in_.value();
    in.laser_age_s = exec::ToSeconds(ctx.now - scan_in_.stamp());
    in.front_clearance_m =
        algorithms::FrontClearance(scan.x_m.data(), scan.y_m.data(), scan.count, robot_radius_m_,
                                   algorithms::kFrontLateralMargin_m);
  }
  previous_ = algorithms::GovernVelocity(in, previous_, limits_, frame_s_);
  VelocityMsg out;
  out.v_mps = previous_.v_mps;
  out.omega_radps = previous_.omega_radps;
  out.stop_reason = static_cast<uint8_t>(previous_.reason);
  safe_out_.Publish(out, ctx.now);
  return previous_.reason == algorithms::StopReason::kNone ? exec::StepStatus::kOk
                                                           : exec::StepStatus::kDegraded;
}

}  // namespace toponav::tasks
