#include "exec/sampled_cpu_meter.h"

#include <algorithm>

#include "exec/clock.h"

namespace toponav::exec {

int64_t SampledCpuMeter::MonotonicNs() { return MonotonicNow().count(); }
int64_t SampledCpuMeter::ThreadCpuNs() { return ThreadCpuNow().count(); }

SampledCpuMeter::SampledCpuMeter(int sample_every_frames, ReadNs wall, ReadNs cpu)
    : sample_every_(std::max(1, sample_every_frames)), wall_(wall), cpu_(cpu) {}

void SampledCpuMeter::BeginFrame() {
  sampling_ = frame_ % sample_every_ == 0;
  ++frame_;
  if (!sampling_) return;
  frame_cpu0_ = cpu_();
  frame_wall0_ = wall_();
  ++cpu_reads_;
}

void SampledCpuMeter::EndFrame() {
  if (!sampling_) return;
  const int64_t wall = wall_() - frame_wall0_;
  const int64_t cpu = cpu_() - frame_cpu0_;
  ++cpu_reads_;
  // A frame too short to tell (the clocks' resolution) keeps the last share.
  if (wall < 1000) return;
  share_ = std::clamp(static_cast<double>(cpu) / static_cast<double>(wall), 0.0, 1.0);
}

}  // namespace toponav::exec
