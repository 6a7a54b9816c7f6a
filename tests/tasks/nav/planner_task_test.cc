// planner alone: waits for a map pose, plans once along the node graph, republishes the same
// route, and reports a cut graph as degraded.
#include "tasks/nav/planner_task.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::TaskHarness;

// Nodes every 0.2 m along y = 0 from x = 0 to 4 m.
std::vector<algorithms::Pose2d> Corridor(double gap_from_m = 100.0) {
  std::vector<algorithms::Pose2d> nodes;
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.2 * i;
    if (x > gap_from_m && x < gap_from_m + 1.0) continue;
    nodes.push_back({x, 0.0, 0.0});
  }
  return nodes;
}

TEST(PlannerTask, WaitsForAPoseThenPlansOnce) {
  algorithms::RoutePlanner planner(Corridor());
  PlannerTask task(&planner, {4.0, 0.0, 0.0});
  TaskHarness h(&task, "planner");
  EXPECT_EQ(h.Step(0), exec::StepStatus::kNoInput);
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  MapPoseMsg p;
  pose.Publish(p, TaskHarness::At(1));
  EXPECT_EQ(h.Step(50), exec::StepStatus::kOk);
  const RouteMsg route = h.Output<RouteMsg>(kChannelRoute).value();
  EXPECT_EQ(route.id, 1U);
  ASSERT_GE(route.count, 4U);  // a goal every metre, then the goal itself
  EXPECT_DOUBLE_EQ(route.x_m[route.count - 1], 4.0);
  for (uint32_t i = 0; i + 1 < route.count; ++i) EXPECT_LT(route.x_m[i], route.x_m[i + 1]);
  p.x_m = 2.0;  // a new pose does not replan once a route exists
  pose.Publish(p, TaskHarness::At(100));
  EXPECT_EQ(h.Step(100), exec::StepStatus::kOk);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).value().id, 1U);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).seq(), 2U);
}

TEST(PlannerTask, CutGraphIsDegradedWithAnEmptyRoute) {
  algorithms::RoutePlanner planner(Corridor(1.5));
  PlannerTask task(&planner, {4.0, 0.0, 0.0});
  TaskHarness h(&task, "planner");
  auto pose = h.Input<MapPoseMsg>(kChannelMapPose);
  pose.Publish(MapPoseMsg{}, TaskHarness::At(0));
  EXPECT_EQ(h.Step(0), exec::StepStatus::kDegraded);
  EXPECT_EQ(h.Output<RouteMsg>(kChannelRoute).value().count, 0U);
}

}  // namespace
}  // namespace toponav::tasks
