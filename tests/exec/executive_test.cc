#include "exec/executive.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "exec/log/recorder.h"
#include "exec/log/replay.h"
#include "exec/worker.h"

namespace toponav::exec {
namespace {

struct Counter {
  int64_t value = 0;
  void HashInto(Hasher& h) const { h.Add(value); }
};

// Publishes its release count on `out` and logs what it saw on `in` (if any).
class Probe final : public Task {
 public:
  Probe(std::string name, std::string out, std::string in, std::vector<std::string>* log)
      : name_(std::move(name)), out_name_(std::move(out)), in_name_(std::move(in)), log_(log) {}
  Status Wire(ChannelBus& bus) override {
    if (!out_name_.empty()) out_ = bus.Provide<Counter>(out_name_);
    if (!in_name_.empty()) in_ = bus.Subscribe<Counter>(in_name_);
    return Status::Ok();
  }
  StepStatus Step(const StepContext& ctx) override {
    ++releases_;
    std::string entry = std::to_string(ctx.frame) + ":" + name_;
    if (!in_name_.empty())
      entry += "(" + std::to_string(in_.has_value() ? in_.value().value : -1) + ")";
    if (ctx.degrade) entry += "[degraded]";
    log_->push_back(entry);
    if (!out_name_.empty()) out_.Publish({releases_}, ctx.now);
    last_now_ = ctx.now;
    random_ = ctx.rng->NextU64();
    return StepStatus::kOk;
  }
  int64_t releases_ = 0;
  Duration last_now_{0};
  uint64_t random_ = 0;

 private:
  std::string name_, out_name_, in_name_;
  std::vector<std::string>* log_;
  Writer<Counter> out_;
  Reader<Counter> in_;
};

// Reports scripted CPU times per task index (ns); 0 when not scripted.
class ScriptedMeter final : public ExecutionMeter {
 public:
  void Start(int) override {}
  Sample Stop(int task) override {
    auto it = cpu_ns.find(task);
    int64_t ns = 0;
    if (it != cpu_ns.end() && !it->second.empty()) {
      ns = it->second.front();
      it->second.erase(it->second.begin());
    }
    return {ns, ns};
  }
  std::map<int, std::vector<int64_t>> cpu_ns;
};

TaskSpec Spec(const char* name, int period_ms, int offset_ms,
              OverloadPolicy p = OverloadPolicy::kRunLate, Criticality c = Criticality::kNormal) {
  return {name, period_ms, offset_ms, 1000, c, p};
}

TEST(ExecutiveTest, TableOrderWithinFrameAndLatestValueSemantics) {
  std::vector<std::string> log;
  // reader runs before the writer in the table: it sees the previous frame's value.
  Probe early("early", "", "x", &log);
  Probe writer("writer", "x", "", &log);
  Probe late("late", "", "x", &log);
  VirtualClock clock;
  ScriptedMeter meter;
  Executive e({}, &clock, &meter);
  e.AddTask(Spec("early", 20, 0), &early);
  e.AddTask(Spec("writer", 20, 0), &writer);
  e.AddTask(Spec("late", 20, 0), &late);
  ASSERT_TRUE(e.Start().ok());
  e.Run(2);
  const std::vector<std::string> want = {"0:early(-1)", "0:writer", "0:late(1)",
                                         "1:early(1)",  "1:writer", "1:late(2)"};
  EXPECT_EQ(log, want);
}

TEST(ExecutiveTest, ReleaseTimesAreOffsetPlusKPeriodAndClockAdvances) {
  std::vector<std::string> log;
  Probe slow("slow", "", "", &log);
  VirtualClock clock;
  ScriptedMeter meter;
  Executive e({}, &clock, &meter);
  e.AddTask(Spec("slow", 100, 60), &slow);
  ASSERT_TRUE(e.Start().ok());
  e.Run(23);
  EXPECT_EQ(log, (std::vector<std::string>{"3:slow", "8:slow", "13:slow", "18:slow"}));
  EXPECT_EQ(slow.last_now_, Milliseconds(360));
  EXPECT_EQ(clock.Now(), Milliseconds(22 * 20));
  EXPECT_EQ(e.task_stats()[0].releases, 4);
}

TEST(ExecutiveTest, RefusesReaderWithoutWriterNamingTaskAndChannel) {
  std::vector<std::string> log;
  Probe reader("planner", "", "route", &log);
  VirtualClock clock;
  ScriptedMeter meter;
  Executive e({}, &clock, &meter);
  e.AddTask(Spec("planner", 20, 0), &reader);
  const Status s = e.Start();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("'route'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("planner"), std::string::npos) << s.message();
}

TEST(ExecutiveTest, RefusesTwoWriters) {
  std::vector<std::string> log;
  Probe a("a", "x", "", &log);
  Probe b("b", "x", "", &log);
  VirtualClock clock;
  ScriptedMeter meter;
  Executive e({}, &clock, &meter);
  e.AddTask(Spec("a", 20, 0), &a);
  e.AddTask(Spec("b", 20, 0), &b);
  const Status s = e.Start();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("two writers"), std::string::npos) << s.message();
}

TEST(ExecutiveTest, SkipNextPolicySkipsOneReleaseAfterOverrun) {
  std::vector<std::string> log;
  Probe t("t", "", "", &log);
  VirtualClock clock;
  ScriptedMeter meter;
  meter.cpu_ns[0] = {5'000'000};  // first release: 5 ms against a 1 ms budget
  ExecutiveOptions o;
  o.enforce_overload = true;
  Executive e(o, &clock, &meter);
  e.AddTask(Spec("t", 20, 0, OverloadPolicy::kSkipNext), &t);
  ASSERT_TRUE(e.Start().ok());
  e.Run(4);
  EXPECT_EQ(log, (std::vector<std::string>{"0:t", "2:t", "3:t"}));
  EXPECT_EQ(e.task_stats()[0].overruns, 1);
  EXPECT_EQ(e.task_stats()[0].skips, 1);
  EXPECT_EQ(e.task_stats()[0].releases, 4);
}

TEST(ExecutiveTest, DegradePolicyFlagsNextRelease) {
  std::vector<std::string> log;
  Probe t("t", "", "", &log);
  VirtualClock clock;
  ScriptedMeter meter;
  meter.cpu_ns[0] = {0, 2'000'000};
  ExecutiveOptions o;
  o.enforce_overload = true;
  Executive e(o, &clock, &meter);
  e.AddTask(Spec("t", 20, 0, OverloadPolicy::kDegrade), &t);
  ASSERT_TRUE(e.Start().ok());
  e.Run(4);
  EXPECT_EQ(log, (std::vector<std::string>{"0:t", "1:t", "2:t[degraded]", "3:t"}));
  EXPECT_EQ(e.task_stats()[0].degraded_runs, 1);
}

TEST(ExecutiveTest, VirtualClockNeverLetsMeasuredTimeChangeTheSchedule) {
  std::vector<std::string> log;
  Probe t("t", "", "", &log);
  VirtualClock clock;
  ScriptedMeter meter;
  meter.cpu_ns[0] = {5'000'000, 5'000'000, 5'000'000};
  Executive e({}, &clock, &meter);  // enforce_overload off
  e.AddTask(Spec("t", 20, 0, OverloadPolicy::kSkipNext), &t);
  ASSERT_TRUE(e.Start().ok());
  e.Run(3);
  EXPECT_EQ(log.size(), 3U);
  EXPECT_EQ(e.task_stats()[0].overruns, 3);  // still counted
  EXPECT_EQ(e.task_stats()[0].skips, 0);
}

// Keeps every irregular schedule the executive reports, and hands them back in a second run as
// a log's replay does.
class ScheduleTape final : public FrameObserver, public Environment {
 public:
  void OnIrregularSchedule(int64_t frame, Duration, const std::vector<uint8_t>& actions) override {
    recorded[frame] = actions;
  }
  void OnFrameEnd(int64_t frame, Duration, const std::vector<uint64_t>&) override {
    observed.push_back(frame);
  }
  void Advance(int64_t frame, Duration) override { frame_ = frame; }
  const std::vector<uint8_t>* RecordedSchedule() const override {
    if (!replaying) return nullptr;
    auto it = recorded.find(frame_);
    return it == recorded.end() ? nullptr : &it->second;
  }
  std::map<int64_t, std::vector<uint8_t>> recorded;
  std::vector<int64_t> observed;
  bool replaying = false;

 private:
  int64_t frame_ = -1;
};

// Runs a skip_next row and a degrade row for 6 frames; `meter` decides the overruns.
std::vector<std::string> RunPolicies(ExecutionMeter* meter, bool enforce, ScheduleTape* tape,
                                     uint64_t* run_hash) {
  std::vector<std::string> log;
  Probe s("s", "sx", "", &log);
  Probe d("d", "dx", "", &log);
  VirtualClock clock;
  ExecutiveOptions o;
  o.enforce_overload = enforce;
  Executive e(o, &clock, meter);
  e.AddTask(Spec("s", 20, 0, OverloadPolicy::kSkipNext), &s);
  e.AddTask(Spec("d", 20, 0, OverloadPolicy::kDegrade), &d);
  e.SetEnvironment(tape);
  e.AddObserver(tape);
  EXPECT_TRUE(e.Start().ok());
  e.Run(6);
  *run_hash = e.run_hash();
  return log;
}

TEST(ExecutiveTest, WhatThePoliciesDidIsReportedAndReplayedBitForBit) {
  ScheduleTape tape;
  ScriptedMeter overrunning;
  overrunning.cpu_ns[0] = {0, 5'000'000};        // s overruns in frame 1: skipped in frame 2
  overrunning.cpu_ns[1] = {0, 0, 0, 2'000'000};  // d overruns in frame 3: degraded in frame 4
  uint64_t recorded_hash = 0;
  const std::vector<std::string> recorded = RunPolicies(&overrunning, true, &tape, &recorded_hash);
  const std::vector<uint8_t> skipped = {static_cast<uint8_t>(TaskAction::kSkipped),
                                        static_cast<uint8_t>(TaskAction::kRan)};
  const std::vector<uint8_t> degraded = {static_cast<uint8_t>(TaskAction::kRan),
                                         static_cast<uint8_t>(TaskAction::kDegraded)};
  ASSERT_EQ(tape.recorded.size(), 2U);  // only the frames that were not as usual
  EXPECT_EQ(tape.recorded[2], skipped);
  EXPECT_EQ(tape.recorded[4], degraded);

  // Replayed on the virtual clock, where no policy reacts, with no overrun at all: the same steps.
  tape.replaying = true;
  ScriptedMeter quiet;
  uint64_t replay_hash = 0;
  EXPECT_EQ(RunPolicies(&quiet, false, &tape, &replay_hash), recorded);
  EXPECT_EQ(replay_hash, recorded_hash);
  // Without the recorded schedule the run differs: the test can tell.
  tape.replaying = false;
  uint64_t plain_hash = 0;
  EXPECT_NE(RunPolicies(&quiet, false, &tape, &plain_hash), recorded);
  EXPECT_NE(plain_hash, recorded_hash);
}

// A real clock that is already far behind at the first frame.
class LateClock final : public Clock {
 public:
  Duration Now() const override { return now_; }
  void SleepUntil(Duration deadline) override {
    if (deadline > now_) now_ = deadline;
  }
  bool is_virtual() const override { return false; }
  Duration now_ = Milliseconds(200);  // 10 frames of 20 ms late
};

TEST(ExecutiveTest, FramesSkippedToCatchUpAreObservedWithEveryTaskSkipped) {
  std::vector<std::string> log;
  Probe t("t", "tx", "", &log);
  LateClock clock;
  ScriptedMeter meter;
  ScheduleTape tape;
  Executive e({}, &clock, &meter);
  e.AddTask(Spec("t", 20, 0), &t);
  e.AddObserver(&tape);
  ASSERT_TRUE(e.Start().ok());
  e.Run(1);
  // Frames 0-9 were skipped, frame 10 ran: a log still holds every frame, 0 to 10.
  ASSERT_EQ(tape.observed.size(), 11U);
  EXPECT_EQ(tape.observed.front(), 0);
  EXPECT_EQ(tape.observed.back(), 10);
  EXPECT_EQ(tape.recorded.size(), 10U);
  EXPECT_EQ(tape.recorded[9], std::vector<uint8_t>{static_cast<uint8_t>(TaskAction::kSkipped)});
  EXPECT_EQ(log, std::vector<std::string>{"10:t"});
  EXPECT_EQ(e.frame_stats().missed_frames, 10);
}

// Through a real bag: the recorder writes the schedule, the replay source hands it back.
TEST(ExecutiveTest, ASkippedReleaseOnTheRobotReplaysFromTheBag) {
  const std::filesystem::path bag = std::filesystem::temp_directory_path() /
                                    ("toponav_schedule_" + std::to_string(getpid()) + ".bag");
  std::vector<std::string> recorded;
  {
    Probe s("s", "sx", "", &recorded);
    VirtualClock clock;
    ScriptedMeter meter;
    meter.cpu_ns[0] = {0, 0, 5'000'000};  // overruns in frame 2, skipped in frame 3
    ExecutiveOptions o;
    o.enforce_overload = true;
    Executive e(o, &clock, &meter);
    e.AddTask(Spec("s", 20, 0, OverloadPolicy::kSkipNext), &s);
    Status status = Status::Ok();
    std::unique_ptr<log::Recorder> recorder = log::Recorder::Open(bag.string(), 64, &status);
    ASSERT_TRUE(status.ok()) << status.message();
    recorder->WriteMeta("{}");
    e.AddObserver(recorder.get());
    ASSERT_TRUE(e.Start().ok());
    e.Run(6);
    recorder->Close("{}", Milliseconds(120));
    ASSERT_TRUE(recorder->status().ok());
  }
  std::vector<std::string> replayed;
  Probe s("s", "sx", "", &replayed);
  VirtualClock clock;
  ScriptedMeter meter;
  Executive e({}, &clock, &meter);
  e.AddTask(Spec("s", 20, 0, OverloadPolicy::kSkipNext), &s);
  log::ReplaySource source;
  ASSERT_TRUE(source.Open(bag.string()).ok());
  e.SetEnvironment(&source);
  ASSERT_TRUE(e.Start().ok());
  log::ReplayVerifier verifier(&source, &e.bus());
  e.AddObserver(&verifier);
  while (source.LoadNextFrame()) e.RunFrame();
  EXPECT_TRUE(source.status().ok()) << source.status().message();
  EXPECT_EQ(verifier.first_difference(), "");
  EXPECT_EQ(verifier.frames_verified(), 6);
  EXPECT_EQ(replayed, recorded);
  EXPECT_EQ(recorded, (std::vector<std::string>{"0:s", "1:s", "2:s", "4:s", "5:s"}));
  std::filesystem::remove(bag);
}

TEST(WorkerTest, TheJobRunsOnAnotherThreadAndTakeWaitsForIt) {
  std::thread::id ran_on;
  int runs = 0;
  Worker worker([&] {
    ran_on = std::this_thread::get_id();
    ++runs;
  });
  worker.Take();  // nothing in flight: returns at once
  EXPECT_EQ(runs, 0);
  worker.Submit();
  EXPECT_TRUE(worker.in_flight());
  worker.Submit();  // ignored while in flight
  worker.Take();
  EXPECT_FALSE(worker.in_flight());
  EXPECT_EQ(runs, 1);
  EXPECT_NE(ran_on, std::this_thread::get_id());
  worker.Submit();
  worker.Take();
  EXPECT_EQ(runs, 2);
}

TEST(ExecutiveTest, SeededGeneratorsAreDeterministicAndPerTask) {
  auto run = [](uint64_t seed) {
    std::vector<std::string> log;
    Probe a("a", "", "", &log);
    Probe b("b", "", "", &log);
    VirtualClock clock;
    ScriptedMeter meter;
    ExecutiveOptions o;
    o.seed = seed;
    Executive e(o, &clock, &meter);
    e.AddTask(Spec("a", 20, 0), &a);
    e.AddTask(Spec("b", 20, 0), &b);
    EXPECT_TRUE(e.Start().ok());
    e.Run(3);
    return std::make_pair(a.random_, b.random_);
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  EXPECT_NE(run(7).first, run(7).second);
}

TEST(ExecutiveTest, RunHashDependsOnChannelValues) {
  auto run = [](int frames) {
    std::vector<std::string> log;
    Probe w("w", "x", "", &log);
    VirtualClock clock;
    ScriptedMeter meter;
    Executive e({}, &clock, &meter);
    e.AddTask(Spec("w", 20, 0), &w);
    EXPECT_TRUE(e.Start().ok());
    e.Run(frames);
    return e.run_hash();
  };
  EXPECT_EQ(run(10), run(10));
  EXPECT_NE(run(10), run(11));
}

}  // namespace
}  // namespace toponav::exec
