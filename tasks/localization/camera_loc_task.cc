#include "tasks/localization/camera_loc_task.h"

#include <algorithm>
#include <cmath>

namespace toponav::tasks {

using algorithms::WrapAngle;

CameraLocTask::CameraLocTask(const algorithms::ReferenceMap* map, int camera_every)
    : map_(map),
      every_(std::max(1, camera_every)),
      dfc_(PanoramaMsg::kWidth, PanoramaMsg::kHeight) {
  if (map_ != nullptr) {
    for (const algorithms::ReferenceNode& n : *map_) nodes_.push_back({n.pose, n.descriptor});
  }
}

exec::Status CameraLocTask::Wire(exec::ChannelBus& bus) {
  pano_in_ = bus.Subscribe<PanoramaMsg>(kChannelPanorama);
  fix_out_ = bus.Provide<PoseFixMsg>(kChannelCameraFix);
  return exec::Status::Ok();
}

exec::StepStatus CameraLocTask::Step(const exec::StepContext& ctx) {
  if (!pano_in_.has_value() || pano_in_.seq() == last_seq_ || pano_in_.stamp() != ctx.now) {
    return exec::StepStatus::kOk;
  }
  last_seq_ = pano_in_.seq();
  if (ctx.frame - last_frame_ < every_) return exec::StepStatus::kOk;
  last_frame_ = ctx.frame;
  if (nodes_.empty()) return exec::StepStatus::kNoInput;
  const PanoramaMsg& pano = pano_in_.value();
  if (!dfc_.Compute(pano.gray, PanoramaMsg::kWidth, PanoramaMsg::kHeight, &current_)) {
    return exec::StepStatus::kDegraded;
  }
  const algorithms::InterpolationResult r =
      algorithms::LocalInterpolation(nodes_, algorithms::Describe(current_));
  if (!r.ok || r.best_node < 0) return exec::StepStatus::kDegraded;
  const algorithms::ReferenceNode& k = (*map_)[static_cast<size_t>(r.best_node)];
  PoseFixMsg msg;
  msg.x_m = r.x_m;
  msg.y_m = r.y_m;
  msg.yaw_rad = WrapAngle(k.pose.yaw_rad + algorithms::HeadingDifference(k.dfc, current_));
  // The camera's accuracy in the simulated protocol (docs/benchmarks/localization.md): about 0.1 m,
  // 0.1 rad.
  msg.covariance = {0.15 * 0.15, 0, 0, 0, 0.15 * 0.15, 0, 0, 0, 0.1 * 0.1};
  msg.node = static_cast<uint32_t>(r.best_node);
  msg.quality = static_cast<uint32_t>(r.candidates);
  fix_out_.Publish(msg, ctx.now);
  ++fixes_;
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
