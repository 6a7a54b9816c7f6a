// guide alone: nothing before odometry, a scan and a goal; a route around the wall it has seen
// to nav's current goal; a new route, to the new goal, when nav moves on; none once nav is done.
#include "tasks/nav/guide_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/circle_scan.h"
#include "tests/support/task_harness.h"

namespace toponav::tasks {
namespace {

using testing::Circle;
using testing::TaskHarness;

struct GuideRig {
  GuideRig() : task(Params()) {}
  static GuideTaskParams Params() {
    GuideTaskParams p;
    p.grid.size_m = 20.0;
    return p;
  }
  GuideTask task;
  TaskHarness h{&task, "guide"};
  exec::Writer<OdometryMsg> odom = h.Input<OdometryMsg>(kChannelOdom);
  exec::Writer<ScanMsg> scan = h.Input<ScanMsg>(kChannelScan);
  exec::Writer<NavStatusMsg> nav = h.Input<NavStatusMsg>(kChannelNav);
  // A scan of a wall at x = 2 from y = -2 to 2, seen from the origin.
  void FeedWall(int64_t frame) {
    std::vector<Circle> wall;
    for (double y = -2.0; y <= 2.0 + 1e-9; y += 0.1) wall.push_back({2.0, y, 0.06});
    std::vector<float> xs, ys;
    testing::ScanCircles({0.0, 0.0, 0.0}, wall, &xs, &ys);
    ScanMsg m;
    m.count = static_cast<uint32_t>(xs.size());
    for (size_t i = 0; i < xs.size(); ++i) m.x_m[i] = xs[i], m.y_m[i] = ys[i];
    scan.Publish(m, TaskHarness::At(frame, 200));
    odom.Publish(OdometryMsg{}, TaskHarness::At(frame, 200));
  }
  void Goal(int64_t frame, uint32_t index, double x_m, double y_m) {
    NavStatusMsg s;
    s.goal_index = index;
    s.goals_total = 2;
    s.goal_x_m = x_m;
    s.goal_y_m = y_m;
    nav.Publish(s, TaskHarness::At(frame, 200));
  }
  exec::StepStatus Step(int64_t frame) { return h.Step(frame, 200); }
  const GuideMsg& guide() const { return h.Output<GuideMsg>(kChannelGuide).value(); }
  bool published() const { return h.Output<GuideMsg>(kChannelGuide).has_value(); }
};

TEST(GuideTask, NothingBeforeOdometryScanAndGoal) {
  GuideRig r;
  r.odom.Publish(OdometryMsg{}, TaskHarness::At(0));
  EXPECT_EQ(r.Step(0), exec::StepStatus::kNoInput);
  EXPECT_FALSE(r.published());
}

TEST(GuideTask, RoutesAroundTheWallToNavsGoal) {
  GuideRig r;
  r.FeedWall(0);
  r.Goal(0, 0, 4.0, 0.0);
  ASSERT_EQ(r.Step(0), exec::StepStatus::kOk);
  const GuideMsg& g = r.guide();
  ASSERT_GE(g.count, 3U);
  EXPECT_EQ(g.goal_index, 0U);
  EXPECT_EQ(g.search, static_cast<uint8_t>(algorithms::RouteSearch::kFound));
  EXPECT_FLOAT_EQ(g.x_m[g.count - 1], 4.0f);
  EXPECT_FLOAT_EQ(g.y_m[g.count - 1], 0.0f);
  // It goes round an end of the wall (|y| > 2 at x = 2).
  double widest = 0.0;
  for (uint32_t i = 0; i < g.count; ++i) widest = std::max(widest, std::abs(double{g.y_m[i]}));
  EXPECT_GT(widest, 2.0);
}

TEST(GuideTask, ANewGoalGetsANewRouteAndDoneClearsIt) {
  GuideRig r;
  r.FeedWall(0);
  r.Goal(0, 0, 4.0, 0.0);
  (void)r.Step(0);
  const uint32_t first = r.guide().route_id;
  r.Goal(1, 1, -3.0, 1.0);
  (void)r.Step(1);
  EXPECT_NE(r.guide().route_id, first);
  EXPECT_EQ(r.guide().goal_index, 1U);
  ASSERT_GT(r.guide().count, 0U);
  EXPECT_FLOAT_EQ(r.guide().x_m[r.guide().count - 1], -3.0f);
  NavStatusMsg done;
  done.done = true;
  done.goal_index = done.goals_total = 2;
  r.nav.Publish(done, TaskHarness::At(2, 200));
  (void)r.Step(2);
  EXPECT_EQ(r.guide().count, 0U);
}

}  // namespace
}  // namespace toponav::tasks
