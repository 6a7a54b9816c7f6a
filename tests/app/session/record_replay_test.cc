// End-to-end: simulate, record, replay bit for bit; corrupt and truncated logs are reported.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "exec/app/session/session.h"
#include "exec/log/bag_reader.h"
#include "tests/support/temp_dir.h"

namespace toponav::app {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  return toponav::testing::TempDir("record_replay", name);
}

SessionResult Sim(const fs::path& dir, double seconds, bool record, uint64_t seed = 1) {
  SimArgs args;
  args.out_dir = dir.string();
  args.duration_s = seconds;
  args.record = record;
  args.quiet = true;
  args.config.executive.seed = seed;
  args.config.nav.controller = NavControllerKind::kScripted;  // the rounded square
  args.config.text =
      "executive:\n  seed: " + std::to_string(seed) + "\nnav:\n  controller: scripted\n";
  return RunSim(args);
}

SessionResult Replay(const fs::path& bag) {
  ReplayArgs args;
  args.log_path = bag.string();
  args.verify = true;
  args.quiet = true;
  return RunReplay(args);
}

std::vector<char> ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteAll(const fs::path& p, const std::vector<char>& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

TEST(RecordReplayTest, SameInputsGiveSameRunHash) {
  const SessionResult a = Sim(TempDir("a"), 10.0, false);
  const SessionResult b = Sim(TempDir("b"), 10.0, false);
  const SessionResult c = Sim(TempDir("c"), 10.0, false, /*seed=*/2);
  ASSERT_EQ(a.exit_code, 0);
  EXPECT_EQ(a.frames, 500);
  EXPECT_EQ(a.run_hash, b.run_hash);
  EXPECT_NE(a.run_hash, c.run_hash);
}

TEST(RecordReplayTest, SummaryHasTheContractKeys) {
  const fs::path dir = TempDir("summary");
  ASSERT_EQ(Sim(dir, 2.0, true).exit_code, 0);
  std::ifstream in(dir / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  for (const char* key : {"frames", "missed_frames", "run_hash", "tasks"}) {
    EXPECT_TRUE(s.contains(key)) << key;
  }
  ASSERT_FALSE(s["tasks"].empty());
  for (const char* key : {"name", "period_ms", "budget_us", "releases", "overruns", "skips",
                          "cpu_us_p50", "cpu_us_p99", "cpu_us_max"}) {
    EXPECT_TRUE(s["tasks"][0].contains(key)) << key;
  }
  EXPECT_EQ(s["frames"], 100);
  EXPECT_TRUE(fs::exists(dir / "run.png"));
  EXPECT_TRUE(fs::exists(dir / "run.bag"));
}

TEST(RecordReplayTest, RecordedRunReplaysToTheSameHash) {
  const fs::path dir = TempDir("replay");
  const SessionResult rec = Sim(dir, 20.0, true);
  ASSERT_EQ(rec.exit_code, 0);
  const SessionResult rep = Replay(dir / "run.bag");
  EXPECT_EQ(rep.exit_code, 0);
  EXPECT_EQ(rep.frames, rec.frames);
  EXPECT_EQ(rep.run_hash, rec.run_hash);
}

TEST(RecordReplayTest, EveryFlippedByteIsReportedNeverCrashes) {
  const fs::path dir = TempDir("flip");
  ASSERT_EQ(Sim(dir, 3.0, true).exit_code, 0);
  const std::vector<char> good = ReadAll(dir / "run.bag");
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> pick(0, good.size() - 1);
  for (int i = 0; i < 60; ++i) {
    std::vector<char> bad = good;
    const size_t at = pick(rng);
    bad[at] = static_cast<char>(bad[at] ^ (1 << (i % 8)));
    WriteAll(dir / "flip.bag", bad);
    const SessionResult r = Replay(dir / "flip.bag");
    EXPECT_NE(r.exit_code, 0) << "flip at byte " << at << " went unnoticed";
  }
}

TEST(RecordReplayTest, TruncatedLogExitsTwoAfterVerifyingCompleteChunks) {
  const fs::path dir = TempDir("truncate");
  ASSERT_EQ(Sim(dir, 30.0, true).exit_code, 0);
  std::vector<char> bytes = ReadAll(dir / "run.bag");
  bytes.resize(bytes.size() * 2 / 3);
  WriteAll(dir / "cut.bag", bytes);
  const SessionResult r = Replay(dir / "cut.bag");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_GT(r.frames, 100);  // the complete chunks were replayed
}

TEST(RecordReplayTest, LogOfAKilledRecorderReadsUpToItsLastCompleteChunk) {
  const fs::path dir = TempDir("killed");
  const pid_t child = fork();
  if (child == 0) {
    Sim(dir, 3600.0, true);
    _exit(0);
  }
  // Wait (bounded) until a few chunks are on disk, then pull the plug. The log is written as
  // run.bag.active and renamed to run.bag only when the run closes it.
  const fs::path active = dir / "run.bag.active";
  for (int i = 0; i < 2000; ++i) {
    std::error_code ec;
    if (fs::exists(active) && fs::file_size(active, ec) > 2'500'000) break;
    usleep(5000);
  }
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  EXPECT_FALSE(fs::exists(dir / "run.bag"));  // no half log under the final name
  const SessionResult r = Replay(active);
  EXPECT_EQ(r.exit_code, 2);  // cut short: reported, not crashed on
  EXPECT_GT(r.frames, 500);
}

TEST(RecordReplayTest, MissingAndGarbageLogsExitTwo) {
  const fs::path dir = TempDir("garbage");
  EXPECT_EQ(Replay(dir / "none.bag").exit_code, 2);
  WriteAll(dir / "junk.bag", std::vector<char>(5000, 'x'));
  EXPECT_EQ(Replay(dir / "junk.bag").exit_code, 2);
}

}  // namespace
}  // namespace toponav::app

#include "exec/app/session/ros_messages.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/log/replay.h"
#include "hal/sim/sim_environment.h"

namespace toponav::app {
namespace {

// What RViz, Foxglove and PlotJuggler read: the merged scan, the map pose with map -> odom, and
// the route, in their standard types, beside the odometry.
TEST(RecordReplayTest, TheBagCarriesScanMapPoseAndRouteInStandardTypes) {
  const fs::path dir = TempDir("topics");
  SimArgs args;
  ASSERT_TRUE(
      LoadConfig(std::string(TOPONAV_SOURCE_DIR) + "/config/kobuki.yaml", &args.config).ok());
  args.world_path = std::string(TOPONAV_SOURCE_DIR) + "/config/worlds/two_rooms.yaml";
  args.quiet = true;
  // Explore the world and save its map, then route over the map to the far room, recorded.
  SimArgs explore = args;
  explore.mission = "explore";
  explore.save_map_path = (dir / "map.tpm").string();
  explore.out_dir = (dir / "explore").string();
  ASSERT_EQ(RunSim(explore).exit_code, 0);
  args.map_path = explore.save_map_path;
  args.has_route_to = true;
  args.route_to = {3.5, 1.8, 0.0};
  args.has_map_start = true;  // where the exploration started: no global start to wait for
  args.out_dir = dir.string();
  args.duration_s = 6.0;
  args.record = true;
  // 6 s is not enough to arrive: the run says so (time_limit), and its log is whole.
  ASSERT_EQ(RunSim(args).exit_code, 1);
  exec::log::BagReader reader;
  ASSERT_TRUE(reader.Open((dir / "run.bag").string()).ok());
  std::map<std::string, int> count;
  std::map<std::string, std::string> type;
  int map_to_odom = 0;
  exec::log::BagMessage msg;
  while (reader.Next(&msg)) {
    ++count[msg.topic];
    type[msg.topic] = msg.connection->datatype;
    if (msg.topic == "/tf") {
      const std::string bytes(msg.data.begin(), msg.data.end());
      if (bytes.find("map") != std::string::npos) ++map_to_odom;
    }
  }
  ASSERT_TRUE(reader.status().ok()) << reader.status().message();
  EXPECT_EQ(type["/scan"], "sensor_msgs/LaserScan");
  EXPECT_EQ(type["/toponav/map_pose"], "geometry_msgs/PoseWithCovarianceStamped");
  EXPECT_EQ(type["/toponav/route"], "nav_msgs/Path");
  EXPECT_GE(count["/scan"], 50);  // 10 Hz for 6 s
  EXPECT_GE(count["/toponav/map_pose"], 10);
  EXPECT_GE(count["/toponav/route"], 1);
  EXPECT_GE(map_to_odom, 10);
  EXPECT_EQ(count["/tf_static"], 1);  // the lasers' mounts, once at the start: a replay places them
  EXPECT_EQ(type["/tf_static"], "tf2_msgs/TFMessage");
  // Each laser's own scan, in its frame, beside the merged one.
  EXPECT_EQ(type["/scan_front"], "sensor_msgs/LaserScan");
  EXPECT_EQ(count["/scan_front"], count["/scan"]);
  EXPECT_EQ(count["/scan_rear"], count["/scan"]);
  EXPECT_EQ(Replay(dir / "run.bag").exit_code, 0);  // and replay accepts them
}

// An explore mission's bag carries the explored occupancy grid once, after its last frame, and
// still replays bit for bit.
TEST(RecordReplayTest, AnExploreBagCarriesTheExploredGridOnce) {
  const fs::path dir = TempDir("explored_grid");
  SimArgs args;
  ASSERT_TRUE(
      LoadConfig(std::string(TOPONAV_SOURCE_DIR) + "/config/kobuki.yaml", &args.config).ok());
  args.world_path = std::string(TOPONAV_SOURCE_DIR) + "/config/worlds/two_rooms.yaml";
  args.mission = "explore";
  args.out_dir = dir.string();
  args.duration_s = 20.0;
  args.record = true;
  args.quiet = true;
  ASSERT_EQ(RunSim(args).exit_code, 1);  // cut by the 20 s limit: time_limit
  exec::log::BagReader reader;
  ASSERT_TRUE(reader.Open((dir / "run.bag").string()).ok());
  int grids = 0;
  std::string grid_type;
  size_t grid_bytes = 0;
  int map_to_odom = 0, static_frames = 0;  // RViz's fixed frame `map` reaches odom while exploring
  exec::log::BagMessage msg;
  while (reader.Next(&msg)) {
    const std::string bytes(msg.data.begin(), msg.data.end());
    if (msg.topic == "/tf" && bytes.find("map") != std::string::npos) ++map_to_odom;
    static_frames += msg.topic == "/tf_static" && bytes.find("laser_front") != std::string::npos;
    if (msg.topic != "/map") continue;
    ++grids;
    grid_type = msg.connection->datatype;
    grid_bytes = msg.data.size();
  }
  ASSERT_TRUE(reader.status().ok()) << reader.status().message();
  EXPECT_EQ(grids, 1);
  EXPECT_EQ(grid_type, "nav_msgs/OccupancyGrid");
  EXPECT_GT(grid_bytes, 10000U);  // a room's worth of 5 cm cells
  EXPECT_GE(map_to_odom, 190);    // at 10 Hz for 20 s
  EXPECT_EQ(static_frames, 1);
  EXPECT_EQ(Replay(dir / "run.bag").exit_code, 0);
}

// Replaying with a changed stack (here: a faster scripted drive) names the first frame, task and
// channel that differ.
TEST(RecordReplayTest, DivergenceNamesFrameTaskAndChannel) {
  const fs::path dir = TempDir("diverge");
  ASSERT_EQ(Sim(dir, 5.0, true).exit_code, 0);
  exec::log::ReplaySource source;
  ASSERT_TRUE(source.Open((dir / "run.bag").string()).ok());
  for (const TelemetryTopic& t : kTelemetryTopics) source.ExpectTopic(t.topic, t.type());
  Config changed;
  changed.nav.controller = NavControllerKind::kScripted;
  changed.drive.speed_mps = 0.25;  // the recording drove at 0.3 m/s
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  exec::Executive executive(ExecutiveOptionsFrom(changed), &clock, &meter);
  executive.SetEnvironment(&source);
  RobotStack stack;
  ASSERT_TRUE(
      stack
          .Build(changed,
                 {source.Stream("base"), source.Stream("laser_front"), source.Stream("laser_rear")},
                 {}, &executive)
          .ok());
  ASSERT_TRUE(executive.Start().ok());
  exec::log::ReplayVerifier verifier(&source, &executive.bus());
  executive.AddObserver(&verifier);
  while (source.LoadNextFrame() && verifier.first_difference().empty()) executive.RunFrame();
  ASSERT_TRUE(source.status().ok()) << source.status().message();
  EXPECT_NE(verifier.first_difference().find("task 'drive', channel 'cmd_vel'"), std::string::npos)
      << verifier.first_difference();
  EXPECT_NE(verifier.first_difference().find("frame 1,"), std::string::npos)
      << verifier.first_difference();
}

}  // namespace
}  // namespace toponav::app
