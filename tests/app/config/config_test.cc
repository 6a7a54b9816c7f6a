#include "exec/app/config/config.h"
#include "exec/app/stack/task_params.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "exec/app/stack/task_table.h"

namespace toponav::app {
namespace {

TEST(ConfigTest, EmptyTextGivesDefaults) {
  Config c;
  ASSERT_TRUE(ParseConfig("", "t.yaml", &c).ok());
  EXPECT_EQ(c.executive.frame_ms, 20);
  EXPECT_DOUBLE_EQ(c.odometry.wheel_base_m, 0.230);
}

TEST(ConfigTest, ReadsValues) {
  Config c;
  ASSERT_TRUE(
      ParseConfig("executive: {seed: 7}\nrobot:\n  max_speed_mps: 0.5\n", "t.yaml", &c).ok());
  EXPECT_EQ(c.executive.seed, 7U);
  EXPECT_DOUBLE_EQ(c.governor.max_speed_mps, 0.5);
}

TEST(ConfigTest, ReadsTheEkfsProcessNoiseAndTheGuide) {
  Config c;
  ASSERT_TRUE(ParseConfig("localization:\n  ekf_q_yaw_per_rad: 0.02\n  ekf_reacquire_after: 9\n"
                          "nav:\n  guide: false\n  guide_cell_m: 0.2\n",
                          "t.yaml", &c)
                  .ok());
  EXPECT_DOUBLE_EQ(c.localization.ekf.q_yaw_per_rad, 0.02);
  EXPECT_EQ(c.localization.ekf.reacquire_after, 9);
  EXPECT_FALSE(c.nav.guide);
  EXPECT_DOUBLE_EQ(c.nav.guide_task.grid.cell_m, 0.2);
  // A guide grid too large for memory names its key.
  const exec::Status s =
      ParseConfig("nav:\n  guide_size_m: 400\n  guide_cell_m: 0.05\n", "t.yaml", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("t.yaml:2: key 'nav.guide_size_m'"), std::string::npos) << s.message();
}

TEST(ConfigTest, ReadsExplorationAndItsPeer) {
  Config c;
  ASSERT_TRUE(ParseConfig("explore:\n  method: frontier\n  tau_s_m: 3.0\n  tau_p_m: 1.2\n"
                          "  source_scaling: false\n  planner_frequency_hz: 1.0\n",
                          "t.yaml", &c)
                  .ok());
  EXPECT_EQ(c.explore.task.method, tasks::ExploreMethod::kFrontier);
  EXPECT_DOUBLE_EQ(c.explore.task.vantage.local.tau_s_m, 3.0);
  EXPECT_DOUBLE_EQ(c.explore.task.vantage.local.tau_p_m, 1.2);
  EXPECT_FALSE(c.explore.task.frontier.source_scaling);
  const tasks::ExploreTaskParams p = ExploreParamsFrom(c);
  EXPECT_EQ(p.method, tasks::ExploreMethod::kFrontier);
  EXPECT_DOUBLE_EQ(p.frontier.planner_period_s, 1.0);
  EXPECT_DOUBLE_EQ(p.vantage.local.tau_s_m, 3.0);
  EXPECT_DOUBLE_EQ(p.vantage.local.robot_radius_m, c.robot.radius_m);
  // tau_p must stay below tau_s (section 3.5.1), naming the key.
  const exec::Status s = ParseConfig("explore:\n  tau_s_m: 1.0\n  tau_p_m: 1.0\n", "t.yaml", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("explore.tau_p_m"), std::string::npos) << s.message();
}

TEST(ConfigTest, UnknownKeyNamesKeyAndLine) {
  Config c;
  const exec::Status s = ParseConfig("robot:\n  max_sped_mps: 0.5\n", "t.yaml", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("t.yaml:2"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("robot.max_sped_mps"), std::string::npos) << s.message();
}

TEST(ConfigTest, OutOfRangeNamesTheRange) {
  Config c;
  const exec::Status s = ParseConfig("safety:\n  cmd_timeout_s: 99\n", "t.yaml", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("safety.cmd_timeout_s"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("[0.02, 10]"), std::string::npos) << s.message();
}

TEST(ConfigTest, WrongTypeAndSyntaxError) {
  Config c;
  EXPECT_FALSE(ParseConfig("executive:\n  frame_ms: fast\n", "t.yaml", &c).ok());
  EXPECT_FALSE(ParseConfig("executive:\n  seed: -3\n", "t.yaml", &c).ok());
  const exec::Status s = ParseConfig("a: [1, 2\n", "t.yaml", &c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("syntax"), std::string::npos) << s.message();
}

TEST(ConfigTest, TaskOverridesApplyAndUnknownTaskIsRefused) {
  Config c;
  ASSERT_TRUE(
      ParseConfig("tasks:\n  drive: {budget_us: 777, overload: degrade}\n", "t.yaml", &c).ok());
  std::vector<exec::TaskSpec> table = TaskTableFor(StackShape{});
  ASSERT_TRUE(ApplyTaskOverrides(c, &table).ok());
  for (const exec::TaskSpec& t : table) {
    if (t.name == "drive") {
      EXPECT_EQ(t.budget_us, 777);
      EXPECT_EQ(t.overload, exec::OverloadPolicy::kDegrade);
      EXPECT_EQ(t.period_ms, 100);  // unchanged
    }
  }
  Config bad;
  ASSERT_TRUE(ParseConfig("tasks:\n  plannr: {budget_us: 1}\n", "t.yaml", &bad).ok());
  const exec::Status s = ApplyTaskOverrides(bad, &table);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("plannr"), std::string::npos);
  Config enum_bad;
  EXPECT_FALSE(ParseConfig("tasks:\n  drive: {criticality: urgent}\n", "t.yaml", &enum_bad).ok());
}

TEST(ConfigTest, ShippedConfigLoads) {
  Config c;
  const exec::Status s = LoadConfig(TOPONAV_SOURCE_DIR "/config/kobuki.yaml", &c);
  EXPECT_TRUE(s.ok()) << s.message();
}

}  // namespace
}  // namespace toponav::app

namespace toponav::app {
namespace {

TEST(ConfigTest, ControllerIsParsedIntoItsKindAndAnUnknownOneIsRefusedWithItsLine) {
  Config c;
  ASSERT_TRUE(ParseConfig("nav:\n  controller: astar-dwa\n", "t.yaml", &c).ok());
  EXPECT_EQ(c.nav.controller, NavControllerKind::kAstarDwa);
  EXPECT_STREQ(ToString(c.nav.controller), "astar-dwa");
  for (NavControllerKind k :
       {NavControllerKind::kReactive, NavControllerKind::kAstarDwa, NavControllerKind::kScripted}) {
    EXPECT_EQ(ParseNavController(ToString(k)), k);
  }
  Config bad;
  const exec::Status s = ParseConfig("nav:\n  controller: fast\n", "t.yaml", &bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("t.yaml:2"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("fast"), std::string::npos) << s.message();
}

TEST(ConfigTest, KeysThatAreNotNamesAreRefusedNotThrown) {
  // YAML complex keys ("? ..."), at the top level and inside a section (found by fuzzing).
  for (const char* text : {"? [a, b]\n: 1\n", "nav:\n  ? tau_c_m: 1.0\n    # x\n",
                           "tasks:\n  ? [drive]\n  : {budget_us: 1}\n"}) {
    Config c;
    const exec::Status s = ParseConfig(text, "t.yaml", &c);
    EXPECT_FALSE(s.ok()) << text;
    EXPECT_NE(s.message().find("t.yaml:"), std::string::npos) << s.message();
  }
  Config c;
  std::ifstream crash(TOPONAV_SOURCE_DIR "/tests/data/fuzz_config_complex_key.yaml");
  std::stringstream text;
  text << crash.rdbuf();
  ASSERT_FALSE(text.str().empty());
  EXPECT_FALSE(ParseConfig(text.str(), "crash.yaml", &c).ok());
}

}  // namespace
}  // namespace toponav::app
