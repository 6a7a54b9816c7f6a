// laser_loc alone: a fix from the scan matched against the nearest reference node, only in
// frames with a new scan, every `laser_every` scans, and none without a node nearby.
#include "tasks/localization/laser_loc_task.h"

#include <gtest/gtest.h>

#include "tests/support/room_scan.h"
#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using algorithms::Pose2d;
using testing::TaskHarness;

algorithms::ReferenceMap OneNode(const Pose2d& pose) {
  algorithms::ReferenceMap map(1);
  map[0].pose = pose;
  testing::RoomScan(pose, &map[0].xs, &map[0].ys);
  return map;
}

ScanMsg ToMsg(const std::vector<double>& xs, const std::vector<double>& ys) {
  ScanMsg m;
  m.count = static_cast<uint32_t>(std::min(xs.size(), ScanMsg::kMaxPoints));
  for (size_t i = 0; i < m.count; ++i) {
    m.x_m[i] = static_cast<float>(xs[i]);
    m.y_m[i] = static_cast<float>(ys[i]);
  }
  return m;
}

ScanMsg ScanFrom(const Pose2d& pose) {
  std::vector<double> xs, ys;
  testing::RoomScan(pose, &xs, &ys);
  return ToMsg(xs, ys);
}

struct LaserLocRig {
  explicit LaserLocRig(const algorithms::ReferenceMap* map, int every, double degenerate = 0.0)
      : task(map, every, degenerate) {}
  LaserLocTask task;
  TaskHarness h{&task, "laser_loc"};
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Writer<MapPoseMsg> pose = h.Input<MapPoseMsg>(kChannelMapPose);
  void Prior(const Pose2d& p, int64_t frame, uint64_t restarts = 0) {
    MapPoseMsg m;
    m.restarts = restarts;
    m.x_m = p.x_m;
    m.y_m = p.y_m;
    m.yaw_rad = p.yaw_rad;
    pose.Publish(m, TaskHarness::At(frame));
  }
};

TEST(LaserLocTask, FixRecoversThePoseFromAPerturbedPrior) {
  const algorithms::ReferenceMap map = OneNode({1.0, 1.0, 0.0});
  LaserLocRig r(&map, 1);
  const Pose2d truth{1.15, 0.9, 0.05};
  r.Prior({1.05, 1.0, 0.0}, 0);
  r.scan.Publish(ScanFrom(truth), TaskHarness::At(0));
  EXPECT_EQ(r.h.Step(0), exec::StepStatus::kOk);
  const auto fix = r.h.Output<PoseFixMsg>(kChannelLaserFix);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix.value().x_m, truth.x_m, 0.01);
  EXPECT_NEAR(fix.value().y_m, truth.y_m, 0.01);
  EXPECT_NEAR(fix.value().yaw_rad, truth.yaw_rad, 0.005);
  EXPECT_GE(fix.value().covariance[0], 1e-4);  // floored at 1 cm
  EXPECT_EQ(fix.value().node, 0U);
}

TEST(LaserLocTask, WorksOnlyOnNewScansAndEveryNth) {
  const algorithms::ReferenceMap map = OneNode({1.0, 1.0, 0.0});
  LaserLocRig r(&map, 2);
  r.Prior({1.0, 1.0, 0.0}, 0);
  r.scan.Publish(ScanFrom({1.0, 1.0, 0.0}), TaskHarness::At(0));
  (void)r.h.Step(0);
  (void)r.h.Step(1);  // the same scan, a frame later: nothing
  EXPECT_EQ(r.task.fixes(), 1U);
  r.scan.Publish(ScanFrom({1.0, 1.0, 0.0}), TaskHarness::At(5));
  (void)r.h.Step(5);  // the second scan is skipped (every 2nd)
  EXPECT_EQ(r.task.fixes(), 1U);
  r.scan.Publish(ScanFrom({1.0, 1.0, 0.0}), TaskHarness::At(10));
  (void)r.h.Step(10);
  EXPECT_EQ(r.task.fixes(), 2U);
}

TEST(LaserLocTask, NoNodeNearbyIsDegradedWithoutAFix) {
  const algorithms::ReferenceMap map = OneNode({1.0, 1.0, 0.0});
  LaserLocRig r(&map, 1);
  r.Prior({4.0, -1.5, 0.0}, 0);  // 3.5 m from the node
  r.scan.Publish(ScanFrom({4.0, -1.5, 0.0}), TaskHarness::At(0));
  EXPECT_EQ(r.h.Step(0), exec::StepStatus::kDegraded);
  EXPECT_FALSE(r.h.Output<PoseFixMsg>(kChannelLaserFix).has_value());
}

// A map of two nodes: the L-shaped room (every direction constrained) and, far from it, a
// featureless corridor (walls 2 m apart, longer than the laser's reach) along x.
struct RoomAndCorridor {
  RoomAndCorridor() : map(OneNode({1.0, 1.0, 0.0})) {
    map.resize(2);
    map[1].pose = corridor_node;
    testing::SegmentScan(corridor_node, walls, 5.6, 0.003, &map[1].xs, &map[1].ys);
  }
  ScanMsg CorridorScan(const Pose2d& truth) const {
    std::vector<double> xs, ys;
    testing::SegmentScan(truth, walls, 5.6, 0.003, &xs, &ys);
    return ToMsg(xs, ys);
  }
  const std::vector<std::array<double, 4>> walls = {{0, 1, 60, 1}, {0, -1, 60, -1}};
  const Pose2d corridor_node{30.0, 0.0, 0.0};
  algorithms::ReferenceMap map;
};

// Along a corridor's axis the prior is kept (and the fix says it does not know it) only once a
// match constraining every direction has anchored it since the filter's last start: before, and
// after a restart (a global start decimetres off), the corridor is matched in every direction.
TEST(LaserLocTask, AlongACorridorThePriorIsKeptOnlyOnceAnchored) {
  const RoomAndCorridor world;
  LaserLocRig r(&world.map, 1, 2.0);
  const Pose2d truth{30.6, 0.05, 0.02}, prior{30.9, 0.0, 0.0};  // 0.3 m off along the axis
  r.Prior(prior, 0);
  r.scan.Publish(world.CorridorScan(truth), TaskHarness::At(0));
  EXPECT_EQ(r.h.Step(0), exec::StepStatus::kOk);
  EXPECT_FALSE(r.task.anchored());
  EXPECT_EQ(r.task.degenerate_fixes(), 0U);  // not anchored: matched in every direction

  r.Prior({1.05, 1.0, 0.0}, 1);  // in the room: anchored
  r.scan.Publish(ScanFrom({1.1, 0.95, 0.03}), TaskHarness::At(1));
  EXPECT_EQ(r.h.Step(1), exec::StepStatus::kOk);
  EXPECT_TRUE(r.task.anchored());

  r.Prior(prior, 2);  // back in the corridor: the prior stands along the axis
  r.scan.Publish(world.CorridorScan(truth), TaskHarness::At(2));
  EXPECT_EQ(r.h.Step(2), exec::StepStatus::kOk);
  EXPECT_EQ(r.task.degenerate_fixes(), 1U);
  const auto fix = r.h.Output<PoseFixMsg>(kChannelLaserFix);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix.value().x_m, prior.x_m, 0.01);
  EXPECT_NEAR(fix.value().y_m, truth.y_m, 0.01);  // across it: the scan's
  EXPECT_GT(fix.value().covariance[0], 0.9);      // (1 m)^2 along the axis (x)
  EXPECT_LT(fix.value().covariance[4], 1e-3);

  r.Prior(prior, 3, 1);  // the filter started afresh: not anchored any more
  r.scan.Publish(world.CorridorScan(truth), TaskHarness::At(3));
  EXPECT_EQ(r.h.Step(3), exec::StepStatus::kOk);
  EXPECT_FALSE(r.task.anchored());
  EXPECT_EQ(r.task.degenerate_fixes(), 1U);
}

// Off (degenerate_info 0): the corridor never keeps the prior, anchored or not.
TEST(LaserLocTask, WithTheCorridorHandlingOffThePriorIsNeverKept) {
  const RoomAndCorridor world;
  LaserLocRig r(&world.map, 1, 0.0);
  r.Prior({1.05, 1.0, 0.0}, 0);
  r.scan.Publish(ScanFrom({1.1, 0.95, 0.03}), TaskHarness::At(0));
  (void)r.h.Step(0);
  r.Prior({30.9, 0.0, 0.0}, 1);
  r.scan.Publish(world.CorridorScan({30.6, 0.05, 0.02}), TaskHarness::At(1));
  EXPECT_EQ(r.h.Step(1), exec::StepStatus::kOk);
  EXPECT_FALSE(r.task.anchored());
  EXPECT_EQ(r.task.degenerate_fixes(), 0U);
}

}  // namespace
}  // namespace toponav::tasks

namespace toponav::tasks {
namespace {

// Keyframes: with no map the first scan becomes node 0 at the prior; later scans are matched
// against the nearest node and a fix 0.8 m from it becomes a new node at the fix's pose. The
// prior drifts (0.1 rad and 0.2 m by the end of a 3 m walk) while the fixes stay on the truth.
// With room for three nodes, the walk's end (beyond 1 m of the third) gets no fix.
TEST(LaserLocTask, KeyframesFollowTheTruthWhileThePriorDrifts) {
  LaserKeyframeParams kf;
  kf.enabled = true;
  kf.spacing_m = 0.8;
  kf.capacity = 3;
  LaserLocTask task(nullptr, 1, 0.0, 0.0, kf);
  TaskHarness h{&task, "laser_loc"};
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Writer<MapPoseMsg> pose = h.Input<MapPoseMsg>(kChannelMapPose);
  double worst_m = 0.0, worst_rad = 0.0;
  for (int k = 0; k <= 30; ++k) {
    const Pose2d truth{-1.0 + 0.1 * k, -1.0, 0.0};
    const double drift = k / 30.0;
    MapPoseMsg prior;
    prior.x_m = truth.x_m + 0.2 * drift;
    prior.y_m = truth.y_m - 0.1 * drift;
    prior.yaw_rad = 0.1 * drift;
    pose.Publish(prior, TaskHarness::At(k));
    scan.Publish(ScanFrom(truth), TaskHarness::At(k));
    (void)h.Step(k);
    if (k == 0) {
      EXPECT_EQ(task.keyframes(), 1u);
      EXPECT_EQ(task.fixes(), 0u);  // node 0 is the prior itself
      continue;
    }
    const auto fix = h.Output<PoseFixMsg>(kChannelLaserFix);
    ASSERT_TRUE(fix.has_value());
    const double last_node_x = task.keyframes() == 3 ? task.keyframe_map()[2].pose.x_m : 1e9;
    if (prior.x_m - last_node_x > 1.0) {  // over 1 m from the last node: the map is full
      EXPECT_LT(fix.stamp(), TaskHarness::At(k)) << "a fix at step " << k;
      continue;
    }
    ASSERT_EQ(fix.stamp(), TaskHarness::At(k)) << "no fix at step " << k;
    worst_m =
        std::max(worst_m, std::hypot(fix.value().x_m - truth.x_m, fix.value().y_m - truth.y_m));
    worst_rad = std::max(worst_rad, std::abs(fix.value().yaw_rad - truth.yaw_rad));
  }
  EXPECT_LT(worst_m, 0.01);
  EXPECT_LT(worst_rad, 0.005);
  // Nodes at -1.0, -0.2 and 0.6 m (or a step later); the fourth is refused: the map is full.
  ASSERT_EQ(task.keyframes(), 3u);
  EXPECT_GE(task.keyframes_refused(), 1u);
  EXPECT_EQ(task.keyframes_unmatched(), 0u);
  for (size_t i = 1; i < 3; ++i) {
    const Pose2d& p = task.keyframe_map()[i].pose;
    EXPECT_NEAR(p.x_m, -1.0 + 0.8 * static_cast<double>(i), 0.11);
    EXPECT_NEAR(p.y_m, -1.0, 0.01);  // at the fix, not at the drifted prior
    EXPECT_NEAR(p.yaw_rad, 0.0, 0.005);
  }
}

// Keyframes sparser than the 1 m reach: a node is still matched up to 1.25 spacings away, so
// they are made at the fixes, none started unmatched.
TEST(LaserLocTask, SparseKeyframesAreMatchedBeyondAMetre) {
  LaserKeyframeParams kf;
  kf.enabled = true;
  kf.spacing_m = 1.5;
  LaserLocTask task(nullptr, 1, 0.0, 0.0, kf);
  TaskHarness h{&task, "laser_loc"};
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Writer<MapPoseMsg> pose = h.Input<MapPoseMsg>(kChannelMapPose);
  for (int k = 0; k <= 35; ++k) {
    const Pose2d truth{-1.0 + 0.1 * k, -1.0, 0.0};
    MapPoseMsg prior;
    prior.x_m = truth.x_m;
    prior.y_m = truth.y_m;
    pose.Publish(prior, TaskHarness::At(k));
    scan.Publish(ScanFrom(truth), TaskHarness::At(k));
    (void)h.Step(k);
  }
  EXPECT_EQ(task.keyframes(), 3u);  // at -1.0, about 0.5 and about 2.0 m
  EXPECT_EQ(task.keyframes_unmatched(), 0u);
  EXPECT_EQ(task.fixes(), 35u);  // every scan but the first, none beyond reach
}

// Without a map and without keyframes, laser_loc has nothing to match against.
TEST(LaserLocTask, NoMapAndNoKeyframesPublishesNothing) {
  LaserLocTask task(nullptr, 1);
  TaskHarness h{&task, "laser_loc"};
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Writer<MapPoseMsg> pose = h.Input<MapPoseMsg>(kChannelMapPose);
  pose.Publish(MapPoseMsg{}, TaskHarness::At(0));
  scan.Publish(ScanFrom({0.0, 0.0, 0.0}), TaskHarness::At(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  EXPECT_EQ(task.keyframes(), 0u);
}

}  // namespace
}  // namespace toponav::tasks
