// camera: takes the newest panorama from the camera and publishes it.
//
//   rate      the task table (exec/app/stack/task_table.cc)
//   inputs    hal::Camera
//   outputs   panorama (PanoramaMsg), stamped with the frame time of arrival
//   missing   no new frame: nothing is published (consumers see the stamp age), kNoInput;
//             frames of the wrong size are rejected by the backend and counted
#pragma once

#include "exec/task.h"
#include "hal/camera.h"
#include "tasks/messages.h"

namespace toponav::tasks {

class CameraTask final : public exec::Task {
 public:
  explicit CameraTask(hal::Camera* camera) : camera_(camera) {}
  exec::Status Wire(exec::ChannelBus& bus) override;
  exec::StepStatus Step(const exec::StepContext& ctx) override;

 private:
  static_assert(PanoramaMsg::kWidth == hal::Panorama::kWidth &&
                PanoramaMsg::kHeight == hal::Panorama::kHeight);
  hal::Camera* camera_;
  exec::Writer<PanoramaMsg> out_;
  hal::Panorama frame_;
  PanoramaMsg msg_;
};

}  // namespace toponav::tasks
