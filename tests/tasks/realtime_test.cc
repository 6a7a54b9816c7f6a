// Real-time properties of the fixed-rate tasks: no heap allocation after start, and the timing
// budget check (CPU-time p99 per task against its declared budget; the measured table is written
// to timing_budgets.json in the working directory so budgets can be set from data).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "algorithms/localization/global_start.h"
#include "exec/app/bench/reference_survey.h"
#include "tests/support/alloc_counter.h"
#include "tests/support/sim_stack.h"

namespace toponav::tasks {
namespace {

// Heap allocations while the executive runs `frames` frames.
int64_t AllocationsIn(exec::Executive* executive, int frames) {
  toponav::testing::ScopedAllocationCount count;
  executive->Run(frames);
  return count.count();
}

app::Config WithCamera() {
  app::Config c;
  c.devices.camera_enabled = true;
  return c;
}

TEST(RealtimeTest, FramesAllocateNothingAfterStart) {
  testing::SimStack s(testing::ScriptedDrive(WithCamera()));
  ASSERT_TRUE(s.build_status.ok());
  s.executive.Run(100);  // warm-up: first feedback, first commands
  const int64_t allocations = AllocationsIn(&s.executive, 3000);
  EXPECT_EQ(allocations, 0);
}

// Both navigation controllers, driving back and forth between goals in the empty room (with a
// post in the way), allocate nothing either: disks, memory, imagination, wavefront, costmap, A*
// and DWA all use buffers sized at construction.
std::vector<algorithms::Pose2d> ShuttleGoals() {
  std::vector<algorithms::Pose2d> goals;
  for (int i = 0; i < 10; ++i)
    goals.push_back(i % 2 == 0 ? algorithms::Pose2d{3.0, 0.5, 0.0}
                               : algorithms::Pose2d{0.0, 0.0, M_PI});
  return goals;
}
algorithms::OccupancyGrid RoomWithPost() {
  algorithms::OccupancyGrid g = testing::EmptyRoom();
  g.FillDisk(1.5, 0.2, 0.2);  // the robot starts at the room's centre, the odom origin
  return g;
}

TEST(RealtimeTest, NavigationControllersAllocateNothingAfterStart) {
  for (const char* controller : {"reactive", "astar-dwa", "astar-dwa on a worker"}) {
    app::Config config;
    const std::string name = controller;
    config.nav.controller = *app::ParseNavController(name.substr(0, name.find(' ')));
    config.nav.task.astar_dwa.defer_plan = name.ends_with("worker");
    // Inline, A* does not fit its frame beside keyframe localization (the thesis ran it on
    // odometry); the others drive on the keyframes' pose, as by default.
    config.localization.keyframes = name != "astar-dwa";
    testing::SimStack s(config, {}, RoomWithPost(), ShuttleGoals());
    ASSERT_TRUE(s.build_status.ok()) << s.build_status.message();
    ASSERT_NE(s.stack.nav(), nullptr);
    s.executive.Run(100);
    const int64_t allocations = AllocationsIn(&s.executive, 3000);
    EXPECT_EQ(allocations, 0) << controller;
    EXPECT_GE(s.stack.nav()->arrived(), 2u) << controller;  // it did drive
  }
}

// The localization tests' setting: the camera on, the shuttle's tour and nodes surveyed along it
// in a room with a post.
struct LocalizationSetting {
  LocalizationSetting() {
    config.localization.enabled = true;
    tour.goals = {{3.0, 0.5, 0.0}, {0.0, 0.0, M_PI}};
    map = app::SurveyReferenceMap(world, tour, 0.2, config.robot.radius_m, 7);
  }
  app::Config config = WithCamera();
  hal::sim::Scenario tour;
  algorithms::OccupancyGrid world = RoomWithPost();
  algorithms::ReferenceMap map;
};

TEST(RealtimeTest, LocalizationTasksAllocateNothingAfterStart) {
  // laser_loc, camera_loc and ekf against nodes surveyed along the shuttle, camera on.
  const LocalizationSetting l;
  const app::Config& config = l.config;
  const hal::sim::Scenario& tour = l.tour;
  const algorithms::OccupancyGrid& world = l.world;
  const algorithms::ReferenceMap& map = l.map;
  ASSERT_GT(map.size(), 10u);
  // Routed over the nodes (the planner task and nav's route input) to a pose before the post,
  // which cuts the surveyed line.
  const algorithms::Pose2d route_to{0.9, 0.15, 0.5};
  testing::SimStack s(config, tour, world, ShuttleGoals(), &map, &route_to);
  ASSERT_TRUE(s.build_status.ok()) << s.build_status.message();
  s.executive.Run(100);
  const int64_t allocations = AllocationsIn(&s.executive, 3000);
  EXPECT_EQ(allocations, 0);
  // And it localized: the map pose follows the truth.
  const auto pose = s.executive.bus().Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose);
  ASSERT_TRUE(pose.has_value());
  EXPECT_GT(pose.value().fused, 20u);
  EXPECT_LT(std::hypot(pose.value().x_m - s.sim.pose().x_m, pose.value().y_m - s.sim.pose().y_m),
            0.05);
  ASSERT_NE(s.stack.nav(), nullptr);
  EXPECT_TRUE(s.stack.nav()->routed());
  EXPECT_GE(s.stack.nav()->goals_total(), 1u);
  EXPECT_EQ(s.stack.nav()->arrived(), s.stack.nav()->goals_total());
}

// Keyframes (no map): laser_loc makes its nodes from the scans as the robot shuttles, into
// buffers reserved at construction, and the EKF, fusing the fixes, keeps the map pose (the odom
// frame at the start) on the truth while a strong gyro bias turns the odometry away from it.
TEST(RealtimeTest, KeyframeLocalizationAllocatesNothingAndHoldsAgainstTheGyroBias) {
  app::Config config;
  config.localization.enabled = true;
  config.localization.keyframes = true;
  config.odometry.gyro_bias_tau_s = 0.0;  // the bias is not learned: the odometry turns with it
  hal::sim::SimEnvironmentParams env;
  env.base.gyro_bias_dps = 0.2;
  testing::SimStack s(config, {}, RoomWithPost(), ShuttleGoals(), nullptr, nullptr, false, false,
                      env);
  ASSERT_TRUE(s.build_status.ok()) << s.build_status.message();
  ASSERT_NE(s.stack.laser_loc(), nullptr);
  s.executive.Run(100);
  const int64_t allocations = AllocationsIn(&s.executive, 3000);
  EXPECT_EQ(allocations, 0);
  const tasks::LaserLocTask& loc = *s.stack.laser_loc();
  EXPECT_GE(loc.keyframes(), 3u);
  EXPECT_GT(loc.fixes(), 100u);
  const auto pose = s.executive.bus().Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose);
  const auto odom = s.executive.bus().Peek<tasks::OdometryMsg>(tasks::kChannelOdom);
  ASSERT_TRUE(pose.has_value() && odom.has_value());
  const hal::sim::SimPose& t = s.sim.pose();  // the start is the world origin
  EXPECT_LT(std::hypot(pose.value().x_m - t.x_m, pose.value().y_m - t.y_m), 0.05);
  EXPECT_LT(std::abs(std::remainder(pose.value().yaw_rad - t.yaw_rad, 2 * M_PI)), 0.025);
  // 62 s at 0.2 deg/s (four times the simulated Kobuki's): the odometry's heading is off by
  // about 0.2 rad.
  EXPECT_GT(std::abs(std::remainder(odom.value().yaw_rad - t.yaw_rad, 2 * M_PI)), 0.15);
  EXPECT_GE(s.stack.nav()->arrived(), 2u);
}

// The global start (no start pose given): the search, one scan match per step, allocates nothing
// from the first frame, finds the start, and the EKF then localizes and the route is driven.
TEST(RealtimeTest, TheGlobalStartAllocatesNothingAndFindsTheStart) {
  const LocalizationSetting l;
  const hal::sim::Scenario& tour = l.tour;
  const algorithms::Pose2d route_to{0.9, 0.15, 0.5};
  testing::SimStack s(l.config, tour, l.world, ShuttleGoals(), &l.map, &route_to, false, true);
  ASSERT_TRUE(s.build_status.ok()) << s.build_status.message();
  ASSERT_NE(s.stack.global_loc(), nullptr);
  s.executive.Run(20);  // the first scans and panorama (the other tasks' first frames)
  const int64_t allocations = AllocationsIn(&s.executive, 3000);
  EXPECT_EQ(allocations, 0);
  const tasks::GlobalStartMsg& g = s.stack.global_loc()->last();
  ASSERT_EQ(g.state, static_cast<uint8_t>(algorithms::GlobalStartState::kLocated));
  // The room is larger than the lasers' reach from its centre: the post and a wall or two fix
  // the start, to a few decimetres; the laser fixes then pull the EKF onto the truth.
  EXPECT_LT(std::hypot(g.x_m - tour.start.x_m, g.y_m - tour.start.y_m), 0.3);
  const auto pose = s.executive.bus().Peek<tasks::MapPoseMsg>(tasks::kChannelMapPose);
  ASSERT_TRUE(pose.has_value());
  EXPECT_LT(std::hypot(pose.value().x_m - s.sim.pose().x_m, pose.value().y_m - s.sim.pose().y_m),
            0.05);
  EXPECT_EQ(s.stack.nav()->arrived(), s.stack.nav()->goals_total());
}

// Exploration from nothing (the explore row handing nav its goals), with each method: the
// explorer, its map (scans, laser pose correction) and the frontier grid and search are sized at
// construction. The explore row's CPU p99 stays inside its budget there too.
algorithms::OccupancyGrid RoomWithWall() {
  algorithms::OccupancyGrid g = testing::EmptyRoom();
  for (double y = -6.0; y < 1.0; y += 0.05) g.FillDisk(1.5, y, 0.1);  // a wall with a way round
  return g;
}

TEST(RealtimeTest, ExplorationAllocatesNothingAfterStartAndKeepsItsBudget) {
  for (const char* method : {"vantage", "frontier"}) {
    app::Config config;
    config.explore.task.method = *app::ParseExploreMethod(method);
    testing::SimStack s(config, {}, RoomWithWall(), {}, nullptr, nullptr, true);
    ASSERT_TRUE(s.build_status.ok()) << s.build_status.message();
    ASSERT_NE(s.stack.explore(), nullptr);
    s.executive.Run(100);
    int64_t allocations = 0;
    double farthest_m = 0.0;  // from the start: it may well be back there at the end
    for (int chunk = 0; chunk < 60; ++chunk) {
      allocations += AllocationsIn(&s.executive, 100);
      farthest_m = std::max(farthest_m, std::hypot(s.sim.pose().x_m, s.sim.pose().y_m));
    }
    EXPECT_EQ(allocations, 0) << method;
    const tasks::ExploreStatusMsg& st = s.stack.explore()->status();
    EXPECT_GE(st.bases, 2u) << method;     // it did explore: goals were handed to nav
    EXPECT_GT(farthest_m, 0.5) << method;  // and drove
    const auto& specs = s.executive.table();
    for (size_t i = 0; i < specs.size(); ++i) {
      if (specs[i].name != "explore") continue;
      const double p99_us =
          static_cast<double>(s.executive.task_stats()[i].cpu_ns.Percentile(0.99)) / 1000.0;
      EXPECT_LE(p99_us, specs[i].budget_us) << method;
    }
  }
}

TEST(RealtimeTest, AllocationCounterCountsAllocations) {
  int64_t n = 0;
  {
    toponav::testing::ScopedAllocationCount count;
    auto* p = new std::vector<int>(100);
    delete p;
    n = count.count();
  }
  EXPECT_GE(n, 2);  // proves the zero above is a measurement
}

TEST(RealtimeTest, CpuTimeP99WithinBudget) {
  // The main job's stack: camera on, the reactive navigator driving the shuttle.
  testing::SimStack s(WithCamera(), {}, RoomWithPost(), ShuttleGoals());
  ASSERT_TRUE(s.build_status.ok());
  s.executive.Run(15000);  // 5 simulated minutes of representative input
  nlohmann::json table = nlohmann::json::array();
  const auto& specs = s.executive.table();
  const auto& stats = s.executive.task_stats();
  for (size_t i = 0; i < specs.size(); ++i) {
    const double p50_us = static_cast<double>(stats[i].cpu_ns.Percentile(0.5)) / 1000.0;
    const double p99_us = static_cast<double>(stats[i].cpu_ns.Percentile(0.99)) / 1000.0;
    table.push_back({{"task", specs[i].name},
                     {"budget_us", specs[i].budget_us},
                     {"cpu_us_p50", p50_us},
                     {"cpu_us_p99", p99_us},
                     {"cpu_us_max", static_cast<double>(stats[i].cpu_ns.max()) / 1000.0},
                     {"runs", stats[i].cpu_ns.count()}});
    EXPECT_LE(p99_us, specs[i].budget_us) << specs[i].name;
    EXPECT_GT(stats[i].cpu_ns.count(), 0) << specs[i].name;
  }
  std::ofstream("timing_budgets.json") << table.dump(2) << "\n";
}

}  // namespace
}  // namespace toponav::tasks
