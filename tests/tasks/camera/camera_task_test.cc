// camera alone: each new panorama is published once, with a running frame count.
#include "tasks/camera/camera_task.h"

#include <gtest/gtest.h>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

TEST(CameraTask, PublishesEachNewPanoramaOnce) {
  testing::FakeCamera camera;
  hal::Panorama p;
  p.device_seq = 41;
  p.gray[123] = 200;
  camera.items.push_back(p);
  CameraTask task(&camera);
  testing::TaskHarness h(&task, "camera");
  EXPECT_EQ(h.Step(3), exec::StepStatus::kOk);
  EXPECT_EQ(h.Step(4), exec::StepStatus::kNoInput);
  const auto out = h.Output<PanoramaMsg>(kChannelPanorama);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out.seq(), 1U);
  EXPECT_EQ(out.value().device_seq, 41U);
  EXPECT_EQ(out.value().frames, 1U);
  EXPECT_EQ(out.value().gray[123], 200);
  EXPECT_EQ(out.stamp(), testing::TaskHarness::At(3));
}

}  // namespace
}  // namespace toponav::tasks
