// global_loc alone: the global start from a merged scan, one candidate per step, waiting for both
// lasers, and given up for good after kMaxAttempts searches that found nothing.
#include "tasks/localization/global_loc_task.h"

#include <gtest/gtest.h>

#include "tests/support/room_scan.h"
#include "tests/support/room_scan_msg.h"
#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using algorithms::GlobalStartState;
using algorithms::Pose2d;
using testing::TaskHarness;

// Reference nodes of the L-shaped room with the pillar (room_scan.h), each with its own scan.
algorithms::ReferenceMap RoomNodes(const std::vector<Pose2d>& poses) {
  algorithms::ReferenceMap map(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    map[i].pose = poses[i];
    testing::RoomScan(poses[i], &map[i].xs, &map[i].ys);
  }
  return map;
}

// The scan with only the front laser's part fresh.
ScanMsg OneLaser(const Pose2d& pose) {
  ScanMsg m = testing::RoomScanMsg(pose);
  m.rear_fresh = false;
  return m;
}

struct GlobalLocRig {
  explicit GlobalLocRig(const algorithms::ReferenceMap* map) : task(map, /*camera=*/false) {}
  GlobalLocTask task;
  TaskHarness h{&task, "global_loc"};
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Reader<GlobalStartMsg> out = h.Output<GlobalStartMsg>(kChannelGlobalStart);
  // Steps until a final outcome is published (or `limit` frames).
  int64_t StepUntilFinal(int64_t from, int64_t limit) {
    for (int64_t f = from; f < from + limit; ++f) {
      (void)h.Step(f);
      if (out.has_value() && out.value().final) return f;
    }
    return -1;
  }
};

TEST(GlobalLocTask, FindsTheRobotBetweenTheNodesFromOneScan) {
  const algorithms::ReferenceMap map =
      RoomNodes({{0.0, 0.0, 0.0}, {3.5, -1.0, 1.0}, {0.0, 2.5, 0.0}});
  GlobalLocRig r(&map);
  const Pose2d truth{0.4, 0.3, 0.6};
  EXPECT_EQ(r.h.Step(0), exec::StepStatus::kNoInput);  // no scan yet
  r.scan.Publish(testing::RoomScanMsg(truth), TaskHarness::At(1));
  ASSERT_GE(r.StepUntilFinal(1, 3000), 0);
  const GlobalStartMsg& m = r.out.value();
  EXPECT_EQ(m.state, static_cast<uint8_t>(GlobalStartState::kLocated));
  EXPECT_EQ(m.attempts, 1u);
  EXPECT_NEAR(m.x_m, truth.x_m, 0.05);
  EXPECT_NEAR(m.y_m, truth.y_m, 0.05);
  EXPECT_NEAR(m.yaw_rad, truth.yaw_rad, 0.02);
  EXPECT_GT(m.candidates, 1);  // one candidate per step: it took several
}

TEST(GlobalLocTask, AScanFromOneLaserWaitsForTheOtherBeforeSearching) {
  const algorithms::ReferenceMap map = RoomNodes({{0.0, 0.0, 0.0}});
  GlobalLocRig r(&map);
  for (int64_t f = 0; f < GlobalLocTask::kWaitForBothScans - 1; ++f) {
    r.scan.Publish(OneLaser({0.2, 0.1, 0.0}), TaskHarness::At(f));
    EXPECT_EQ(r.h.Step(f), exec::StepStatus::kNoInput) << f;
  }
  EXPECT_FALSE(r.out.has_value());
  EXPECT_EQ(r.task.last().attempts, 0u);
  const int64_t f = GlobalLocTask::kWaitForBothScans;
  r.scan.Publish(testing::RoomScanMsg({0.2, 0.1, 0.0}), TaskHarness::At(f));
  EXPECT_EQ(r.h.Step(f), exec::StepStatus::kOk);  // the search begins
  EXPECT_EQ(r.task.last().attempts, 1u);
}

TEST(GlobalLocTask, AnEmptyScanIsTriedOnNewScansThenGivenUpForGood) {
  const algorithms::ReferenceMap map = RoomNodes({{0.0, 0.0, 0.0}});
  GlobalLocRig r(&map);
  ScanMsg empty;
  empty.front_fresh = empty.rear_fresh = true;
  int64_t f = 0;
  for (uint32_t attempt = 1; attempt <= GlobalLocTask::kMaxAttempts; ++attempt, f += 2) {
    r.scan.Publish(empty, TaskHarness::At(f));
    EXPECT_EQ(r.h.Step(f), exec::StepStatus::kDegraded);
    ASSERT_TRUE(r.out.has_value());
    EXPECT_EQ(r.out.value().attempts, attempt);
    EXPECT_NE(r.out.value().state, static_cast<uint8_t>(GlobalStartState::kLocated));
    EXPECT_EQ(r.out.value().final, attempt == GlobalLocTask::kMaxAttempts);
  }
  // Final: a good scan now changes nothing (the EKF never starts; the session says why).
  r.scan.Publish(testing::RoomScanMsg({0.0, 0.0, 0.0}), TaskHarness::At(f));
  EXPECT_EQ(r.h.Step(f), exec::StepStatus::kDegraded);
  EXPECT_EQ(r.task.last().attempts, GlobalLocTask::kMaxAttempts);
}

}  // namespace
}  // namespace toponav::tasks
