// A disk that fills during a run (tests/support/file_size_limit.h: writes fail past N bytes, as
// on a full disk, without root): the frames run on and command the robot as before, the log
// keeps what came first, the previous map survives, and the outcome says what was lost.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "exec/app/session/outcome.h"
#include "exec/app/session/session.h"
#include "tests/support/file_size_limit.h"
#include "tests/support/temp_dir.h"

namespace toponav::app {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return toponav::testing::TempDir("disk_full", name); }

SimArgs Scripted(const fs::path& dir, bool record) {
  SimArgs args;
  args.out_dir = dir.string();
  args.duration_s = 20.0;
  args.record = record;
  args.quiet = true;
  args.config.nav.controller = NavControllerKind::kScripted;  // the rounded square: it moves
  args.config.text = "nav:\n  controller: scripted\n";
  return args;
}

nlohmann::json Summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(DiskFullTest, ALogThatFillsTheDiskStopsAndTheRobotRunsOnAsBefore) {
  const SessionResult baseline = RunSim(Scripted(TempDir("baseline"), false));
  ASSERT_EQ(baseline.exit_code, 0);
  const fs::path dir = TempDir("log_full");
  SessionResult r;
  {
    const testing::FileSizeLimit disk(512 * 1024);  // the bag outgrows it; the summary does not
    r = RunSim(Scripted(dir, true));
  }
  // Every frame ran and the robot was commanded exactly as without the log (the run hash covers
  // every channel, cmd_vel and safe_cmd included).
  EXPECT_EQ(r.frames, baseline.frames);
  EXPECT_EQ(r.run_hash, baseline.run_hash);
  EXPECT_EQ(r.exit_code, 1);
  const nlohmann::json s = Summary(dir);
  EXPECT_EQ(s["outcome"], "log_failed") << s["end_reason"];
  EXPECT_FALSE(s["recording"]["complete"].get<bool>());
  EXPECT_GT(s["recording"]["messages_dropped"].get<int64_t>(), 0);
  EXPECT_GT(s["recording"]["messages_written"].get<int64_t>(), 0);
  // The partial log replays up to its last complete chunk, then says where it was cut (exit 2).
  ReplayArgs replay;
  replay.log_path = (dir / "run.bag").string();
  replay.verify = true;
  replay.quiet = true;
  const SessionResult rep = RunReplay(replay);
  EXPECT_EQ(rep.exit_code, 2);
  EXPECT_GT(rep.frames, 50);
}

TEST(DiskFullTest, AMapThatCannotBeSavedLeavesThePreviousOneAndFailsTheRun) {
  const fs::path dir = TempDir("map_full");
  const fs::path map = dir / "map.tpm";
  std::ofstream(map) << "the previous map";
  SimArgs args;
  args.out_dir = (dir / "run").string();
  args.mission = "explore";
  args.save_map_path = map.string();
  args.quiet = true;
  SessionResult r;
  {
    const testing::FileSizeLimit disk(15000);  // the summary fits; the explored map does not
    r = RunSim(args);
  }
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(Read(map), "the previous map");
  const nlohmann::json s = Summary(dir / "run");
  EXPECT_EQ(s["outcome"], "save_failed") << s["end_reason"];
  EXPECT_NE(s["map"]["error"].get<std::string>().find("cannot write the map"), std::string::npos);
}

TEST(DiskFullTest, ASummaryThatCannotBeWrittenExitsWithItsOwnCode) {
  const fs::path dir = TempDir("summary_full");
  SessionResult r;
  {
    const testing::FileSizeLimit disk(64);
    r = RunSim(Scripted(dir, false));
  }
  EXPECT_EQ(r.exit_code, kExitOutputsLost);
  EXPECT_FALSE(fs::exists(dir / "summary.json"));  // no half summary under its name
}

}  // namespace
}  // namespace toponav::app
