// The robot's meter on scripted clocks: what each release is charged, and how rarely the CPU
// clock (a system call) is read.
#include "exec/sampled_cpu_meter.h"

#include <gtest/gtest.h>

#include "exec/clock.h"
#include "exec/executive.h"

namespace toponav::exec {
namespace {

// The scripted clocks: the test moves them; the meter reads them.
int64_t g_wall_ns = 0, g_cpu_ns = 0;
int g_cpu_reads = 0;
int64_t Wall() { return g_wall_ns; }
int64_t Cpu() {
  ++g_cpu_reads;
  return g_cpu_ns;
}

// One frame of one release that takes `wall_ns`, of which the thread ran `cpu_ns`.
ExecutionMeter::Sample Frame(SampledCpuMeter* m, int64_t wall_ns, int64_t cpu_ns) {
  m->BeginFrame();
  m->Start(0);
  g_wall_ns += wall_ns;
  g_cpu_ns += cpu_ns;
  const ExecutionMeter::Sample s = m->Stop(0);
  m->EndFrame();
  return s;
}

TEST(SampledCpuMeterTest, AThreadNothingPreemptsIsChargedItsWallTime) {
  g_wall_ns = g_cpu_ns = 0;
  SampledCpuMeter m(4, Wall, Cpu);
  for (int f = 0; f < 8; ++f) {
    const ExecutionMeter::Sample s = Frame(&m, 50'000, 50'000);
    EXPECT_EQ(s.wall_ns, 50'000);
    EXPECT_EQ(s.cpu_ns, 50'000);
  }
  EXPECT_DOUBLE_EQ(m.share(), 1.0);
}

TEST(SampledCpuMeterTest, APreemptedThreadIsChargedItsShareFromTheLastSampledFrame) {
  g_wall_ns = g_cpu_ns = 0;
  SampledCpuMeter m(4, Wall, Cpu);
  // Frame 0 is sampled: the thread ran 40 of its 100 us.
  EXPECT_EQ(Frame(&m, 100'000, 40'000).cpu_ns, 100'000);  // charged with the share before it
  EXPECT_DOUBLE_EQ(m.share(), 0.4);
  // Frames 1-3 are not sampled: charged 0.4 of their wall time, whatever they ran.
  EXPECT_EQ(Frame(&m, 10'000, 10'000).cpu_ns, 4'000);
  EXPECT_EQ(Frame(&m, 20'000, 1'000).cpu_ns, 8'000);
  EXPECT_EQ(Frame(&m, 30'000, 30'000).cpu_ns, 12'000);
  // Frame 4 is sampled again: not preempted, the share is back at 1.
  Frame(&m, 100'000, 100'000);
  EXPECT_DOUBLE_EQ(m.share(), 1.0);
  EXPECT_EQ(Frame(&m, 10'000, 10'000).cpu_ns, 10'000);
}

TEST(SampledCpuMeterTest, TheCpuClockIsReadTwiceEverySampledFrameOnly) {
  g_wall_ns = g_cpu_ns = 0;
  g_cpu_reads = 0;
  SampledCpuMeter m(16, Wall, Cpu);
  for (int f = 0; f < 64; ++f) Frame(&m, 20'000, 20'000);
  EXPECT_EQ(g_cpu_reads, 8);  // frames 0, 16, 32 and 48, at their start and end
  EXPECT_EQ(m.cpu_reads(), 8);
}

TEST(SampledCpuMeterTest, AShareAboveOneOrFromATooShortFrameIsNotTaken) {
  g_wall_ns = g_cpu_ns = 0;
  SampledCpuMeter m(1, Wall, Cpu);
  Frame(&m, 100'000, 150'000);  // CPU clock ahead of the wall clock: clamped
  EXPECT_DOUBLE_EQ(m.share(), 1.0);
  Frame(&m, 100'000, 50'000);
  EXPECT_DOUBLE_EQ(m.share(), 0.5);
  Frame(&m, 500, 0);  // under the clocks' resolution: the share stays
  EXPECT_DOUBLE_EQ(m.share(), 0.5);
}

// The executive brackets each frame's releases with BeginFrame and EndFrame.
class CountingMeter final : public ExecutionMeter {
 public:
  void BeginFrame() override { ++begins; }
  void EndFrame() override { ++ends; }
  void Start(int) override { ++starts; }
  Sample Stop(int) override { return {}; }
  int begins = 0, ends = 0, starts = 0;
};

class Nop final : public Task {
 public:
  Status Wire(ChannelBus&) override { return Status::Ok(); }
  StepStatus Step(const StepContext&) override { return StepStatus::kOk; }
};

TEST(SampledCpuMeterTest, TheExecutiveBracketsEveryFrame) {
  VirtualClock clock;
  CountingMeter meter;
  Executive executive(ExecutiveOptions{}, &clock, &meter);
  Nop fast, slow;
  executive.AddTask({"fast", 20, 0, 10, Criticality::kNormal, OverloadPolicy::kRunLate}, &fast);
  executive.AddTask({"slow", 100, 0, 10, Criticality::kNormal, OverloadPolicy::kRunLate}, &slow);
  ASSERT_TRUE(executive.Start().ok());
  executive.Run(10);
  EXPECT_EQ(meter.begins, 10);
  EXPECT_EQ(meter.ends, 10);
  EXPECT_EQ(meter.starts, 12);  // fast in every frame, slow in frames 0 and 5
}

}  // namespace
}  // namespace toponav::exec
