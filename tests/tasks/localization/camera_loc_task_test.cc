// camera_loc alone: a fix from the panorama against the reference nodes' appearance, heading from
// the DFC phase, at most every `camera_every` frames, none without nodes.
#include "tasks/localization/camera_loc_task.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

// A panorama whose content differs with `k` (harmonics in azimuth and elevation), turned by
// `shift` columns.
PanoramaMsg Pattern(int k, int shift = 0) {
  PanoramaMsg p;
  for (int v = 0; v < PanoramaMsg::kHeight; ++v) {
    for (int u = 0; u < PanoramaMsg::kWidth; ++u) {
      const double a = 2.0 * M_PI * (u + shift) / PanoramaMsg::kWidth;
      const double value = 128.0 + 50.0 * std::sin(a + 0.7 * k) +
                           30.0 * std::cos((k + 2) * a) * std::cos(0.03 * (k + 1) * v);
      p.gray[static_cast<size_t>(v) * PanoramaMsg::kWidth + u] =
          static_cast<uint8_t>(std::clamp(value, 0.0, 255.0));
    }
  }
  return p;
}

algorithms::ReferenceMap Nodes() {
  algorithms::DfcComputer dfc(PanoramaMsg::kWidth, PanoramaMsg::kHeight);
  algorithms::ReferenceMap map(4);
  for (int k = 0; k < 4; ++k) {
    algorithms::ReferenceNode& n = map[static_cast<size_t>(k)];
    n.pose = {0.5 * k, 0.0, 0.3};
    const PanoramaMsg p = Pattern(k);
    EXPECT_TRUE(dfc.Compute(p.gray, PanoramaMsg::kWidth, PanoramaMsg::kHeight, &n.dfc));
    n.descriptor = algorithms::Describe(n.dfc);
  }
  return map;
}

TEST(CameraLocTask, SeenNodeGivesItsPoseAndATurnGivesTheHeading) {
  const algorithms::ReferenceMap map = Nodes();
  CameraLocTask task(&map, 1);
  TaskHarness h(&task, "camera_loc");
  auto pano = h.Input<PanoramaMsg>(kChannelPanorama);
  pano.Publish(Pattern(2), TaskHarness::At(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kOk);
  const auto fix = h.Output<PoseFixMsg>(kChannelCameraFix);
  ASSERT_TRUE(fix.has_value());
  EXPECT_EQ(fix.value().node, 2U);
  EXPECT_NEAR(fix.value().yaw_rad, 0.3, 0.02);
  const double turn_rad = 2.0 * M_PI * 32 / PanoramaMsg::kWidth;
  pano.Publish(Pattern(2, 32), TaskHarness::At(1));
  EXPECT_EQ(h.Step(1), exec::StepStatus::kOk);
  EXPECT_NEAR(std::abs(algorithms::WrapAngle(fix.value().yaw_rad - 0.3)), turn_rad, 0.03);
}

TEST(CameraLocTask, AtMostEveryNthFrameAndNothingWithoutNodes) {
  const algorithms::ReferenceMap map = Nodes();
  CameraLocTask task(&map, 5);
  TaskHarness h(&task, "camera_loc");
  auto pano = h.Input<PanoramaMsg>(kChannelPanorama);
  for (int64_t f = 0; f < 10; ++f) {
    pano.Publish(Pattern(1), TaskHarness::At(f));
    (void)h.Step(f);
  }
  EXPECT_EQ(task.fixes(), 2U);  // frames 0 and 5
  const algorithms::ReferenceMap empty;
  CameraLocTask blind(&empty, 1);
  TaskHarness b(&blind, "camera_loc");
  auto p2 = b.Input<PanoramaMsg>(kChannelPanorama);
  p2.Publish(Pattern(1), TaskHarness::At(0));
  EXPECT_EQ(b.Step(0), exec::StepStatus::kNoInput);
}

}  // namespace
}  // namespace toponav::tasks
