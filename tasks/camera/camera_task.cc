#include "tasks/camera/camera_task.h"

namespace toponav::tasks {

exec::Status CameraTask::Wire(exec::ChannelBus& bus) {
  out_ = bus.Provide<PanoramaMsg>(kChannelPanorama);
  return exec::Status::Ok();
}

exec::StepStatus CameraTask::Step(const exec::StepContext& ctx) {
  if (!camera_->Poll(&frame_)) return exec::StepStatus::kNoInput;
  msg_.device_seq = frame_.device_seq;
  ++msg_.frames;
  msg_.gray = frame_.gray;
  out_.Publish(msg_, ctx.now);
  return exec::StepStatus::kOk;
}

}  // namespace toponav::tasks
