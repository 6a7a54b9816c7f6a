#include "exec/executive.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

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
