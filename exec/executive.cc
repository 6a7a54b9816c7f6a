#include "exec/executive.h"

#include <algorithm>

namespace toponav::exec {

void ThreadTimeMeter::Start(int /*task_index*/) {
  wall0_ = MonotonicNow();
  cpu0_ = ThreadCpuNow();
}

ExecutionMeter::Sample ThreadTimeMeter::Stop(int /*task_index*/) {
  const Duration cpu = ThreadCpuNow();
  const Duration wall = MonotonicNow();
  return {(cpu - cpu0_).count(), (wall - wall0_).count()};
}

Executive::Executive(ExecutiveOptions options, Clock* clock, ExecutionMeter* meter)
    : options_(options), clock_(clock), meter_(meter) {}

void Executive::AddTask(const TaskSpec& spec, Task* task) {
  table_.push_back(spec);
  tasks_.push_back(task);
}

Status Executive::Start() {
  for (size_t i = 0; i < tasks_.size(); ++i) {
    bus_.BeginTask(table_[i].name);
    if (Status s = tasks_[i]->Wire(bus_); !s.ok()) {
      return Status::Error("task '" + table_[i].name + "': " + s.message());
    }
  }
  if (Status s = bus_.Validate(); !s.ok()) return s;
  if (Status s = CheckSchedulable(table_, options_.frame_ms, options_.budget_margin); !s.ok()) {
    return s;
  }
  rngs_.clear();
  for (const TaskSpec& spec : table_) rngs_.emplace_back(Rng::DeriveSeed(options_.seed, spec.name));
  stats_.assign(table_.size(), TaskStats{});
  skip_next_.assign(table_.size(), 0);
  degrade_next_.assign(table_.size(), 0);
  hashes_.assign(bus_.channels().size(), 0);
  return Status::Ok();
}

void Executive::RunTask(size_t i, bool frame_late) {
  TaskStats& s = stats_[i];
  ++s.releases;
  if (skip_next_[i] != 0) {
    skip_next_[i] = 0;
    ++s.skips;
    return;
  }
  if (frame_late && table_[i].criticality == Criticality::kBackground) {
    ++s.skips;  // shed background work while catching up
    return;
  }
  StepContext ctx;
  ctx.frame = frame_;
  ctx.now = Milliseconds(frame_ * options_.frame_ms);
  ctx.rng = &rngs_[i];
  ctx.degrade = degrade_next_[i] != 0;
  degrade_next_[i] = 0;
  if (ctx.degrade) ++s.degraded_runs;

  meter_->Start(static_cast<int>(i));
  const StepStatus status = tasks_[i]->Step(ctx);
  const ExecutionMeter::Sample sample = meter_->Stop(static_cast<int>(i));

  ++s.statuses[static_cast<size_t>(status)];
  s.cpu_ns.Record(sample.cpu_ns);
  s.wall_ns.Record(sample.wall_ns);
  if (sample.cpu_ns <= static_cast<int64_t>(table_[i].budget_us) * 1000) return;
  ++s.overruns;
  if (!options_.enforce_overload && clock_->is_virtual()) return;
  switch (table_[i].overload) {
    case OverloadPolicy::kRunLate:
      break;
    case OverloadPolicy::kSkipNext:
      skip_next_[i] = 1;
      break;
    case OverloadPolicy::kDegrade:
      degrade_next_[i] = 1;
      break;
  }
}

void Executive::SkipAhead(int64_t to_frame) {
  for (; frame_ < to_frame; ++frame_) {
    ++frame_stats_.missed_frames;
    for (size_t i = 0; i < table_.size(); ++i) {
      if (!IsReleased(table_[i], options_.frame_ms, frame_)) continue;
      ++stats_[i].releases;
      ++stats_[i].skips;
    }
  }
}

void Executive::RunFrame() {
  const Duration frame_len = Milliseconds(options_.frame_ms);
  Duration release = frame_ * frame_len;
  clock_->SleepUntil(release);
  Duration start = clock_->Now();
  if (!clock_->is_virtual() && start - release > options_.max_catchup_frames * frame_len) {
    SkipAhead(start / frame_len);
    release = frame_ * frame_len;
  }
  const Duration lateness = start - release;
  frame_stats_.lateness_ns.Record(lateness.count());
  const bool late = lateness >= frame_len;
  if (late) ++frame_stats_.missed_frames;

  if (environment_ != nullptr) environment_->Advance(frame_, release);
  for (size_t i = 0; i < tasks_.size(); ++i) {
    if (IsReleased(table_[i], options_.frame_ms, frame_)) RunTask(i, late);
  }
  const auto& channels = bus_.channels();
  for (size_t c = 0; c < channels.size(); ++c) {
    hashes_[c] = channels[c]->Hash();
    run_hash_.Add(hashes_[c]);
  }
  for (FrameObserver* observer : observers_) observer->OnFrameEnd(frame_, release, hashes_);
  ++frame_stats_.frames;
  ++frame_;
}

void Executive::Run(int64_t frames, const std::atomic<bool>* stop) {
  for (int64_t n = 0; n < frames; ++n) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) return;
    RunFrame();
  }
}

}  // namespace toponav::exec
