// The declarative task table: which rows a shape gives, in which order, and the overrides.
#include "exec/app/stack/task_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace toponav::app {
namespace {

std::vector<std::string> Names(const std::vector<exec::TaskSpec>& table) {
  std::vector<std::string> names;
  for (const exec::TaskSpec& t : table) names.push_back(t.name);
  return names;
}

StackShape Full() {
  StackShape s;
  s.lasers = s.camera = s.localization = s.route = s.guide = true;
  s.drive = DriveKind::kReactive;
  return s;
}

TEST(TaskTable, AnExploreMissionHasTheExploreRowAndNeitherLocalizationNorPlanner) {
  Config config;
  config.localization.enabled = true;
  const StackShape s = ShapeFor(config, 0, true, true, true);
  EXPECT_TRUE(s.explore);
  EXPECT_FALSE(s.localization);
  EXPECT_FALSE(s.route);
  EXPECT_EQ(s.drive, DriveKind::kReactive);  // a controller drives, though no goal was given
  EXPECT_EQ(Names(TaskTableFor(s)),
            (std::vector<std::string>{"base_rx", "laser", "guide", "explore", "drive", "safety",
                                      "monitor", "base_tx"}));
  config.nav.controller = NavControllerKind::kScripted;  // nothing to hand goals to
  EXPECT_FALSE(ShapeFor(config, 0, false, false, true).explore);
}

TEST(TaskTable, ShapesGiveTheirRowsInExecutionOrder) {
  EXPECT_EQ(
      Names(TaskTableFor(Full())),
      (std::vector<std::string>{"base_rx", "laser", "camera", "laser_loc", "camera_loc", "ekf",
                                "planner", "guide", "drive", "safety", "monitor", "base_tx"}));
  StackShape blind;
  blind.lasers = false;
  EXPECT_EQ(Names(TaskTableFor(blind)),
            (std::vector<std::string>{"base_rx", "drive", "safety", "monitor", "base_tx"}));
}

TEST(TaskTable, EveryShapeHasOneRowPerNameAndOneDriveRow) {
  constexpr DriveKind kKinds[] = {DriveKind::kHold, DriveKind::kScripted, DriveKind::kReactive,
                                  DriveKind::kAstarDwa};
  for (int mask = 0; mask < 64; ++mask) {
    StackShape s;
    s.lasers = mask & 1;
    s.camera = mask & 2;
    s.localization = s.lasers && (mask & 4);
    s.route = s.localization && (mask & 8);
    s.drive = kKinds[mask >> 4];
    const std::vector<std::string> names = Names(TaskTableFor(s));
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
    EXPECT_EQ(std::count(names.begin(), names.end(), "drive"), 1);
  }
}

// The robot never moves unless asked: with no goals and no mission the drive row holds the base
// still, whatever the controller; only an explicit nav.controller: scripted drives the square.
TEST(TaskTable, NoGoalsHoldsTheBaseStillUnlessScriptedIsSetExplicitly) {
  Config config;
  EXPECT_EQ(DriveKindFor(config, 0), DriveKind::kHold);
  EXPECT_EQ(ShapeFor(config, 0, false, false, false).drive, DriveKind::kHold);
  config.nav.controller = NavControllerKind::kAstarDwa;
  EXPECT_EQ(DriveKindFor(config, 0), DriveKind::kHold);
  EXPECT_EQ(DriveKindFor(config, 2), DriveKind::kAstarDwa);
  config.devices.lasers_enabled = false;  // goals without lasers: the waypoint follower
  EXPECT_EQ(DriveKindFor(config, 2), DriveKind::kScripted);
  EXPECT_EQ(DriveKindFor(config, 0), DriveKind::kHold);
  config.nav.controller = NavControllerKind::kScripted;
  EXPECT_EQ(DriveKindFor(config, 0), DriveKind::kScripted);
  StackShape hold;
  hold.drive = DriveKind::kHold;
  const std::vector<exec::TaskSpec> table = TaskTableFor(hold);
  ASSERT_EQ(table[2].name, "drive");
  EXPECT_EQ(table[2].budget_us, 100);
  EXPECT_EQ(table[2].period_ms, 100);
}

TEST(TaskTable, DriveRowFollowsTheController) {
  StackShape s;
  s.drive = DriveKind::kScripted;
  EXPECT_EQ(TaskTableFor(s)[2].budget_us, 300);
  s.drive = DriveKind::kAstarDwa;
  EXPECT_EQ(TaskTableFor(s)[2].budget_us, 12000);
  EXPECT_EQ(TaskTableFor(s)[2].period_ms, 40);
}

TEST(TaskTable, OverrideOfAnAbsentRowIsIgnoredAndAnUnknownNameRefused) {
  Config c;
  ASSERT_TRUE(ParseConfig("tasks:\n  planner: {budget_us: 1500}\n", "t.yaml", &c).ok());
  std::vector<exec::TaskSpec> table = TaskTableFor(StackShape{});
  EXPECT_TRUE(ApplyTaskOverrides(c, &table).ok());
  EXPECT_EQ(table, TaskTableFor(StackShape{}));
  Config bad;
  ASSERT_TRUE(ParseConfig("tasks:\n  plannr: {budget_us: 1}\n", "t.yaml", &bad).ok());
  const exec::Status s = ApplyTaskOverrides(bad, &table);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("planner"), std::string::npos) << s.message();  // lists the names
}

TEST(TaskTable, ShippedConfigsTablesAreSchedulableAndWired) {
  Config c;
  ASSERT_TRUE(LoadConfig(TOPONAV_SOURCE_DIR "/config/kobuki.yaml", &c).ok());
  // As `run` (no goals, no map) and as `sim` with a routed scenario (goals, map, route).
  for (const StackShape& shape : {ShapeFor(c, 0, false, false), ShapeFor(c, 5, true, true)}) {
    std::vector<exec::TaskSpec> table = TaskTableFor(shape);
    ASSERT_TRUE(ApplyTaskOverrides(c, &table).ok());
    const exec::Status s =
        exec::CheckSchedulable(table, c.executive.frame_ms, c.executive.budget_margin);
    EXPECT_TRUE(s.ok()) << s.message();
    const exec::Status w = CheckWiring(c, shape, table);
    EXPECT_TRUE(w.ok()) << w.message();
  }
}

TEST(TaskTable, LocalizationWithoutACameraIsWired) {
  // The EKF reads camera_fix only when a camera_loc row writes it.
  Config c;
  ASSERT_TRUE(ParseConfig("localization: {enabled: true}\ndevices:\n  camera: {enabled: false}\n",
                          "t.yaml", &c)
                  .ok());
  const StackShape shape = ShapeFor(c, 3, true, false);
  ASSERT_TRUE(shape.localization);
  ASSERT_FALSE(shape.camera);
  std::vector<exec::TaskSpec> table = TaskTableFor(shape);
  ASSERT_TRUE(ApplyTaskOverrides(c, &table).ok());
  const exec::Status w = CheckWiring(c, shape, table);
  EXPECT_TRUE(w.ok()) << w.message();
}

TEST(TaskTable, UnknownOverrideNamesItsFileAndLine) {
  Config c;
  ASSERT_TRUE(
      ParseConfig("executive:\n  seed: 3\ntasks:\n  plannr: {budget_us: 1}\n", "t.yaml", &c).ok());
  std::vector<exec::TaskSpec> table = TaskTableFor(StackShape{});
  const exec::Status s = ApplyTaskOverrides(c, &table);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind("t.yaml:4: key 'tasks.plannr'", 0), 0U) << s.message();
}

}  // namespace
}  // namespace toponav::app
