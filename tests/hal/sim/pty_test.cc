// The real serial backends (libserial + the Kobuki and URG drivers) against the simulated
// devices over pseudo-terminals: normal operation, garbage on the line, unplug and replug, and
// the safety stops of the whole stack through real tty descriptors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "algorithms/safety/velocity_governor.h"
#include "exec/app/session/session.h"
#include "exec/app/stack/robot_stack.h"
#include "exec/log/recorder.h"
#include "hal/kobuki/kobuki_base.h"
#include "hal/serial/serial_stream.h"
#include "hal/sim/pty_link.h"
#include "hal/sim/sim_environment.h"
#include "hal/sim/sim_kobuki.h"
#include "hal/sim/sim_urg.h"
#include "hal/urg/urg_laser.h"
#include "tasks/messages.h"
#include "tests/support/sim_stack.h"

namespace toponav::hal {
namespace {

namespace fs = std::filesystem;

std::string LinkPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("toponav_pty_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

exec::Duration Frame(int64_t f) { return exec::Milliseconds(20 * f); }

TEST(PtyTest, KobukiBackendResyncsAfterGarbageAndReconnectsAfterReplug) {
  sim::SimKobuki device(sim::SimKobukiParams{}, 3, {});
  sim::PtyLink link(device.driver_port(), LinkPath("kobuki"));
  std::string error;
  ASSERT_TRUE(link.Plug(&error)) << error;
  SerialStream serial(link.link_path(), LibSerial::BaudRate::BAUD_115200,
                      /*reopen_interval_polls=*/5);
  ASSERT_TRUE(serial.Open(&error)) << error;
  kobuki::KobukiBase base(&serial);
  BaseFeedback fb;
  int64_t f = 0;
  auto step = [&] {
    device.Advance(f, Frame(f));
    ++f;
    if (link.Pump() > 0) link.WaitDriverReadable(200);
    return base.Poll(&fb);
  };
  int got = 0;
  for (int i = 0; i < 20; ++i) got += step() ? 1 : 0;
  EXPECT_GE(got, 19);
  EXPECT_EQ(base.health().frames_ok, static_cast<uint64_t>(got));

  // Garbage, including a false header with a bad checksum, between two frames.
  link.InjectToDriver(std::string("\x13\x37\xAA\x55\x05\x01\x02\x03\x04\x05\x06\xAA", 12));
  const uint64_t before = base.health().frames_ok;
  for (int i = 0; i < 20; ++i) step();
  EXPECT_GE(base.health().frames_ok, before + 19);
  EXPECT_GE(base.health().checksum_errors, 1U);

  // Unplug: no frames, the link counts as lost after 5 polls.
  link.Unplug();
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(step());
  EXPECT_FALSE(base.health().connected);
  // Replug: frames flow again within 1 s (50 frames).
  ASSERT_TRUE(link.Plug(&error)) << error;
  int frames_until_back = 0;
  while (!step() && frames_until_back < 100) ++frames_until_back;
  EXPECT_LE(frames_until_back, 50);
  EXPECT_TRUE(base.health().connected);
  EXPECT_GE(serial.reconnects(), 1U);
}

class ConstantRange final : public sim::RangeSource {
 public:
  double Range(double /*t_s*/, double /*angle_rad*/, double /*max_range_m*/) override {
    return 2.0;
  }
};

TEST(PtyTest, UrgBackendStreamsResyncsAndRestartsAfterReplug) {
  ConstantRange walls;
  sim::SimUrgParams params;
  params.noise_stddev_m = 0.0;
  sim::SimUrg device(params, 5, &walls);
  sim::PtyLink link(device.driver_port(), LinkPath("urg"));
  std::string error;
  ASSERT_TRUE(link.Plug(&error)) << error;
  SerialStream serial(link.link_path(), LibSerial::BaudRate::BAUD_115200, 5);
  ASSERT_TRUE(serial.Open(&error)) << error;
  urg::UrgLaser laser(&serial, 50);
  LaserScan scan;
  int64_t f = 0;
  auto step = [&] {
    link.Pump();  // the driver's commands to the device
    device.Advance(f, Frame(f));
    ++f;
    if (link.Pump() > 0) link.WaitDriverReadable(200);
    return laser.Poll(&scan);
  };
  int scans = 0;
  for (int i = 0; i < 60; ++i) scans += step() ? 1 : 0;
  EXPECT_GE(scans, 10);  // handshake, then 10 Hz
  ASSERT_EQ(scan.count, 682);
  EXPECT_FLOAT_EQ(scan.ranges_m[341], 2.0F);
  EXPECT_NEAR(scan.angle_min_rad, -2.0862, 1e-4);

  link.InjectToDriver("zz\nGARBAGE\n\n");
  const uint64_t ok_before = laser.health().scans_ok;
  for (int i = 0; i < 30; ++i) step();
  EXPECT_GE(laser.health().scans_ok, ok_before + 5);
  EXPECT_GE(laser.health().echo_errors + laser.health().sum_errors, 1U);

  link.Unplug();
  for (int i = 0; i < 60; ++i) step();
  EXPECT_GE(laser.health().timeouts, 1U);
  ASSERT_TRUE(link.Plug(&error)) << error;
  int frames_until_scan = 0;
  while (!step() && frames_until_scan < 200) ++frames_until_scan;
  EXPECT_LE(frames_until_scan, 50);  // within 1 s of the device reappearing
  EXPECT_TRUE(laser.health().connected);
}

// The whole stack with every device behind a pty.
class PtyStack : public ::testing::Test {
 protected:
  struct Pumps final : public exec::Environment {
    sim::SimEnvironment* sim = nullptr;
    std::vector<sim::PtyLink*> links;
    void Advance(int64_t frame, exec::Duration now) override {
      for (auto* l : links) l->Pump();  // commands written during the last frame
      sim->Advance(frame, now);
      for (auto* l : links) {
        if (l->Pump() > 0) l->WaitDriverReadable(200);
      }
    }
  };

  // The stack drives the scripted square (asked for explicitly: without it, the robot holds).
  PtyStack() { config_.nav.controller = app::NavControllerKind::kScripted; }

  void SetUp() override {
    sim_ = std::make_unique<sim::SimEnvironment>(sim::SimEnvironmentParams{}, testing::EmptyRoom(),
                                                 sim::Scenario{}, 11);
    base_link_ = std::make_unique<sim::PtyLink>(sim_->base_port(), LinkPath("stack_base"));
    front_link_ = std::make_unique<sim::PtyLink>(sim_->front_laser_port(), LinkPath("stack_front"));
    rear_link_ = std::make_unique<sim::PtyLink>(sim_->rear_laser_port(), LinkPath("stack_rear"));
    std::string error;
    for (auto* l : {base_link_.get(), front_link_.get(), rear_link_.get()}) {
      ASSERT_TRUE(l->Plug(&error)) << error;
    }
    base_ =
        std::make_unique<SerialStream>(base_link_->link_path(), LibSerial::BaudRate::BAUD_115200);
    front_ =
        std::make_unique<SerialStream>(front_link_->link_path(), LibSerial::BaudRate::BAUD_115200);
    rear_ =
        std::make_unique<SerialStream>(rear_link_->link_path(), LibSerial::BaudRate::BAUD_115200);
    for (auto* s : {base_.get(), front_.get(), rear_.get()}) ASSERT_TRUE(s->Open(&error)) << error;
    pumps_.sim = sim_.get();
    pumps_.links = {base_link_.get(), front_link_.get(), rear_link_.get()};
    executive_ = std::make_unique<exec::Executive>(exec::ExecutiveOptions{}, &clock_, &meter_);
    executive_->SetEnvironment(&pumps_);
    stack_.SetExplore(explore_);
    ASSERT_TRUE(
        stack_.Build(config_, {base_.get(), front_.get(), rear_.get()}, {}, executive_.get()).ok());
    ASSERT_TRUE(executive_->Start().ok());
  }

  app::Config config_;
  bool explore_ = false;  // an explore mission instead of the scripted drive
  exec::VirtualClock clock_;
  exec::ThreadTimeMeter meter_;
  std::unique_ptr<sim::SimEnvironment> sim_;
  std::unique_ptr<sim::PtyLink> base_link_, front_link_, rear_link_;
  std::unique_ptr<SerialStream> base_, front_, rear_;
  Pumps pumps_;
  std::unique_ptr<exec::Executive> executive_;
  app::RobotStack stack_;
};

TEST_F(PtyStack, BumperStopsInTheSameFrame) {
  executive_->Run(150);
  auto safe = executive_->bus().Peek<tasks::VelocityMsg>(tasks::kChannelSafeCmd);
  ASSERT_GT(safe.value().v_mps, 0.05);
  sim_->set_scripted_bumper(1);
  const int64_t frame = executive_->next_frame();
  executive_->RunFrame();
  EXPECT_EQ(safe.stamp(), Frame(frame));
  EXPECT_EQ(safe.value().v_mps, 0.0);
  EXPECT_EQ(safe.value().stop_reason, static_cast<uint8_t>(algorithms::StopReason::kHazard));
  executive_->RunFrame();  // the zero command crossed the pty and reached the base
  EXPECT_EQ(sim_->base().commanded_v_mps(), 0.0);
}

// The default config and no goals: no mission, so no non-zero speed ever crosses the pty, the
// base stays where it started, and the safety task still runs (a bumper is still reported).
class PtyStackWithoutMission : public PtyStack {
 protected:
  void SetUp() override {
    config_ = app::Config{};
    PtyStack::SetUp();
  }
};

TEST_F(PtyStackWithoutMission, NoNonZeroSpeedIsEverSent) {
  const double x0 = sim_->base().pose().x_m, y0 = sim_->base().pose().y_m;
  auto safe = executive_->bus().Peek<tasks::VelocityMsg>(tasks::kChannelSafeCmd);
  int frames_with_command = 0;
  for (int f = 0; f < 500; ++f) {  // 10 s
    executive_->RunFrame();
    EXPECT_EQ(sim_->base().commanded_v_mps(), 0.0) << "frame " << f;
    EXPECT_EQ(sim_->base().commanded_omega_radps(), 0.0) << "frame " << f;
    if (safe.has_value()) {
      ++frames_with_command;
      EXPECT_EQ(safe.value().v_mps, 0.0);
      EXPECT_EQ(safe.value().omega_radps, 0.0);
    }
  }
  EXPECT_GE(frames_with_command, 499);            // the safety task ran every frame
  EXPECT_GT(sim_->base().base_controls(), 400U);  // zero commands did cross the pty
  EXPECT_EQ(sim_->base().moving_base_controls(), 0U);
  EXPECT_EQ(sim_->base().pose().x_m, x0);
  EXPECT_EQ(sim_->base().pose().y_m, y0);
  sim_->set_scripted_bumper(1);
  executive_->RunFrame();
  EXPECT_EQ(safe.value().stop_reason, static_cast<uint8_t>(algorithms::StopReason::kHazard));
}

TEST_F(PtyStack, StaleLaserStops) {
  executive_->Run(150);
  auto safe = executive_->bus().Peek<tasks::VelocityMsg>(tasks::kChannelSafeCmd);
  ASSERT_GT(safe.value().v_mps, 0.05);
  front_link_->Unplug();
  rear_link_->Unplug();
  int frames = 0;
  while (safe.value().stop_reason != static_cast<uint8_t>(algorithms::StopReason::kStaleLaser) &&
         frames < 100) {
    executive_->RunFrame();
    ++frames;
  }
  EXPECT_LE(frames, 16);  // 0.3 s after the last scan, which is at most 0.1 s old
  EXPECT_EQ(safe.value().v_mps, 0.0);
}

// Hardware in the loop (issue 15, item 7): an explore mission over ptys; both lasers unplugged
// mid-drive stop the base, and after the replug exploration goes on where it was.
class PtyStackExploring : public PtyStack {
 protected:
  void SetUp() override {
    config_ = app::Config{};
    // The pseudo-terminals run on the real clock: on a loaded machine the lasers' handshake after
    // the replug can take seconds of frames. The fault timeout must not end the mission first.
    config_.explore.task.fault_timeout_s = 30.0;
    explore_ = true;
    PtyStack::SetUp();
  }
};

TEST_F(PtyStackExploring, AnUnpluggedLaserStopsTheBaseAndExplorationResumesAfterTheReplug) {
  ASSERT_NE(stack_.explore(), nullptr);
  auto safe = executive_->bus().Peek<tasks::VelocityMsg>(tasks::kChannelSafeCmd);
  int frames = 0;
  while ((!safe.has_value() || safe.value().v_mps < 0.05) && frames < 1500) {
    executive_->RunFrame();
    ++frames;
  }
  ASSERT_LT(frames, 1500) << "exploration never drove";
  const uint32_t bases_before = stack_.explore()->status().bases;
  front_link_->Unplug();
  rear_link_->Unplug();
  frames = 0;
  while (safe.value().stop_reason != static_cast<uint8_t>(algorithms::StopReason::kStaleLaser) &&
         frames < 100) {
    executive_->RunFrame();
    ++frames;
  }
  EXPECT_LE(frames, 16);
  EXPECT_EQ(safe.value().v_mps, 0.0);
  for (int f = 0; f < 100; ++f) {  // 2 s unplugged: the base stays stopped
    executive_->RunFrame();
    EXPECT_EQ(safe.value().v_mps, 0.0) << f;
  }
  EXPECT_GT(stack_.explore()->status().fault_steps, 0U);
  EXPECT_FALSE(stack_.explore()->status().finished);  // within explore.fault_timeout_s
  std::string error;
  ASSERT_TRUE(front_link_->Plug(&error)) << error;
  ASSERT_TRUE(rear_link_->Plug(&error)) << error;
  frames = 0;
  while (safe.value().v_mps < 0.05 && frames < 500) {
    executive_->RunFrame();
    ++frames;
  }
  EXPECT_LT(frames, 500) << "it did not drive again after the replug";
  for (int f = 0; f < 3000 && stack_.explore()->status().bases <= bases_before; ++f) {
    executive_->RunFrame();
  }
  EXPECT_GT(stack_.explore()->status().bases, bases_before);  // and found a new vantage point
  EXPECT_NE(stack_.explore()->status().end, static_cast<uint8_t>(algorithms::ExploreEnd::kFault));
}

}  // namespace
}  // namespace toponav::hal

namespace toponav::hal {
namespace {

// A robot run over ptys with the lasers unplugged and plugged back, recorded, then replayed:
// the reconnection must replay at the same read as recorded.
TEST_F(PtyStack, RunWithAnUnplugReplaysBitForBit) {
  const std::string bag = LinkPath("unplug_run.bag");
  exec::Status status = exec::Status::Ok();
  auto recorder = exec::log::Recorder::Open(bag, 64, &status);
  ASSERT_TRUE(recorder) << status.message();
  // A second stack on the same devices, recorded (the fixture's stack stays idle).
  exec::VirtualClock clock;
  exec::ThreadTimeMeter meter;
  exec::Executive executive(exec::ExecutiveOptions{}, &clock, &meter);
  executive.SetEnvironment(&pumps_);
  app::RobotStack stack;
  ASSERT_TRUE(stack
                  .Build(app::Config{},
                         {recorder->Tap("base", base_.get(), 1 << 16),
                          recorder->Tap("laser_front", front_.get(), 1 << 16),
                          recorder->Tap("laser_rear", rear_.get(), 1 << 16)},
                         {}, &executive)
                  .ok());
  ASSERT_TRUE(executive.Start().ok());
  executive.AddObserver(recorder.get());
  recorder->WriteMeta(R"({"config_yaml": ""})");
  executive.Run(100);
  front_link_->Unplug();
  executive.Run(40);
  std::string error;
  ASSERT_TRUE(front_link_->Plug(&error)) << error;
  executive.Run(150);
  EXPECT_GE(front_->reconnects(), 1U);
  recorder->Close(R"({"run_hash": ")" + app::HashHex(executive.run_hash()) + "\"}",
                  exec::Milliseconds(290 * 20));
  app::ReplayArgs replay;
  replay.log_path = bag;
  replay.verify = true;
  replay.quiet = true;
  const app::SessionResult r = app::RunReplay(replay);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.frames, 290);
  EXPECT_EQ(r.run_hash, app::HashHex(executive.run_hash()));
}

}  // namespace
}  // namespace toponav::hal
